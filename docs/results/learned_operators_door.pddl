(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 11)))
  (:action a0_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 2) (= (at_gripper ?v0 lightswitch) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a101_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (light_off) (increase (total-cost) 46)))
  (:action a101_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location0) 199) (increase (total-cost) 46)))
  (:action a101_4
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 199) (increase (total-cost) 46)))
  (:action a101_6
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 199) (increase (total-cost) 46)))
  (:action a101_7
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 199) (increase (total-cost) 46)))
  (:action a101_8
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (over ?gripper0 can) 199) (increase (total-cost) 46)))
  (:action a102_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (light_off)) (increase (total-cost) 573)))
  (:action a102_1
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 573)))
  (:action a102_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location0) 7) (increase (total-cost) 574)))
  (:action a102_3
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location1) 3) (increase (total-cost) 574)))
  (:action a102_4
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 573)))
  (:action a102_5
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 9) (increase (total-cost) 573)))
  (:action a102_6
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 5) (increase (total-cost) 573)))
  (:action a102_7
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 6) (increase (total-cost) 574)))
  (:action a102_8
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 3) (increase (total-cost) 573)))
  (:action a102_9
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (over ?gripper0 can) 1) (increase (total-cost) 574)))
  (:action a105_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v2) 3) (= (open ?v0) 1) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a107_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a108_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 1) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 13)))
  (:action a10_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (grasped can) (increase (total-cost) 9)))
  (:action a110_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 1) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a11_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a121_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a147_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 84)))
  (:action a147_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 84)))
  (:action a147_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location0) 7) (increase (total-cost) 84)))
  (:action a147_3
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location1) 3) (increase (total-cost) 84)))
  (:action a147_4
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 84)))
  (:action a147_5
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 9) (increase (total-cost) 84)))
  (:action a147_6
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 5) (increase (total-cost) 84)))
  (:action a147_7
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 3) (increase (total-cost) 84)))
  (:action a147_8
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 84)))
  (:action a166_10
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (over ?gripper0 can) 4) (increase (total-cost) 61)))
  (:action a166_3
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location0) 11) (increase (total-cost) 61)))
  (:action a166_4
    :parameters (?location1 - location ?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location1) 1) (increase (total-cost) 61)))
  (:action a166_6
    :parameters (?gripper0 - gripper ?location1 - location ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 5) (increase (total-cost) 61)))
  (:action a166_8
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 3) (increase (total-cost) 61)))
  (:action a167_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 1) (= (at_grab_level ?gripper0 can) 1) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a168_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 1) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 11)))
  (:action a168_1
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 1) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (open ?gripper0) 1) (increase (total-cost) 11)))
  (:action a169_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 1) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 1) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a16_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a16_1
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 6)))
  (:action a174_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (open door) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 2) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v2) 2) (<= (at_gripper ?v0 ?v2) 3) (>= (open ?v0) 0) (<= (open ?v0) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a17_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a187_1
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 1) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 14)))
  (:action a18_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a19_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (open ?v0) 0) (<= (open ?v0) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (open ?v0) 0) (<= (open ?v0) 1) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a1_2
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (open ?v0) 1) (increase (total-cost) 7)))
  (:action a210_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location0) 9) (increase (total-cost) 573)))
  (:action a210_3
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at can ?location1) 2) (increase (total-cost) 573)))
  (:action a210_7
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 7) (increase (total-cost) 573)))
  (:action a210_9
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (over ?gripper0 can) 2) (increase (total-cost) 573)))
  (:action a211_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 22)))
  (:action a211_1
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 22)))
  (:action a211_3
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (increase (open ?gripper0) 1) (increase (total-cost) 22)))
  (:action a21_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a22_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a23_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a27_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a2_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open door) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (open ?v0) 0) (<= (open ?v0) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a36_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (locked door)) (increase (total-cost) 19)))
  (:action a36_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (open door) 19) (increase (total-cost) 19)))
  (:action a45_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a46_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a46_1
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 6)))
  (:action a47_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 7)))
  (:action a49_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 7)))
  (:action a4_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a53_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a64_0
    :parameters (?location1 - location ?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 3) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location1) 1) (increase (total-cost) 7)))
  (:action a66_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (locked door) (increase (total-cost) 61)))
  (:action a66_1
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 61)))
  (:action a66_10
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (over ?gripper0 can) 2) (increase (total-cost) 61)))
  (:action a66_11
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 61)))
  (:action a66_2
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 61)))
  (:action a66_3
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location0) 8) (increase (total-cost) 61)))
  (:action a66_4
    :parameters (?location1 - location ?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at can ?location1) 2) (increase (total-cost) 61)))
  (:action a66_5
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location0) 9) (increase (total-cost) 61)))
  (:action a66_6
    :parameters (?gripper0 - gripper ?location1 - location ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 ?location1) 4) (increase (total-cost) 61)))
  (:action a66_7
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 activate) 7) (increase (total-cost) 61)))
  (:action a66_8
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (at_gripper ?gripper0 lightswitch) 4) (increase (total-cost) 61)))
  (:action a66_9
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at can ?location0) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location0) 2) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (open door) 0) (increase (total-cost) 61)))
  (:action a73_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 1) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 2))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 10)))
  (:action a75_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 2) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v2) 2) (<= (at_gripper ?v0 ?v2) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 7)))
  (:action a75_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a7_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 2) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a7_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a83_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a83_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a84_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 8)))
  (:action a89_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 2) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a8_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 2) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a95_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 8)))
  (:action a9_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 1) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (open ?v0) 1) (increase (total-cost) 9)))
)
