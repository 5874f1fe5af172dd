(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a108_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 1) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a112_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 activate) 0) (<= (at_gripper ?v0 activate) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a113_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 activate) 0) (<= (at_gripper ?v0 activate) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 8)))
  (:action a131_2
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 7) (increase (total-cost) 250)))
  (:action a131_4
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 10)))
  (:action a137_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v2) 2) (<= (at_gripper ?v0 ?v2) 3) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 7)))
  (:action a143_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a162_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a180_9
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 7) (increase (total-cost) 61)))
  (:action a181_2
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 2) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (open ?gripper0) 1) (increase (total-cost) 17)))
  (:action a1_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2))
    :effect (and (increase (open ?v0) 1) (increase (total-cost) 6)))
  (:action a20_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 7)))
  (:action a21_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 6)))
  (:action a22_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a23_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 6)))
  (:action a23_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a27_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a39_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (light_off) (increase (total-cost) 61)))
  (:action a39_1
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (locked door) (increase (total-cost) 61)))
  (:action a39_10
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 3) (increase (total-cost) 61)))
  (:action a39_11
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (over ?gripper0 can) 199) (increase (total-cost) 61)))
  (:action a39_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 61)))
  (:action a39_3
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 61)))
  (:action a39_4
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location0) 199) (increase (total-cost) 61)))
  (:action a39_5
    :parameters (?location1 - location ?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location1) 199) (increase (total-cost) 61)))
  (:action a39_6
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 61)))
  (:action a39_7
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 9) (increase (total-cost) 61)))
  (:action a39_8
    :parameters (?gripper0 - gripper ?location1 - location ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 5) (increase (total-cost) 61)))
  (:action a39_9
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 6) (increase (total-cost) 61)))
  (:action a3_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 1) (= (open door) 0))
    :effect (and (decrease (open ?gripper0) 1) (increase (total-cost) 25)))
  (:action a40_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_gripper ?v0 lightswitch) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a41_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a45_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a46_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a4_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a50_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a51_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a53_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a54_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a55_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a57_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a58_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a59_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a5_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 409)))
  (:action a64_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_gripper ?v0 lightswitch) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a6_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 13)))
  (:action a84_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_gripper ?v0 ?v1) 3) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a85_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?v0 can) 0) (= (at_gripper ?v0 ?v2) 2) (= (open door) 0) (>= (open ?v0) 0) (<= (open ?v0) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 7)))
  (:action a87_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 241)))
  (:action a87_1
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 9) (increase (total-cost) 241)))
  (:action a87_2
    :parameters (?gripper0 - gripper ?location1 - location ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 5) (increase (total-cost) 241)))
  (:action a87_3
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 6) (increase (total-cost) 241)))
  (:action a87_4
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 3) (increase (total-cost) 241)))
  (:action a9_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (grasped can) (increase (total-cost) 36)))
  (:action a9_1
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (light_off)) (increase (total-cost) 36)))
  (:action a9_2
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (locked door)) (increase (total-cost) 36)))
  (:action a9_3
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location0) 9) (increase (total-cost) 36)))
  (:action a9_4
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location1) 6) (increase (total-cost) 36)))
  (:action a9_5
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (over ?gripper0 can) 0) (increase (total-cost) 36)))
)
