(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1007_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a103_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a108_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 9)))
  (:action a111_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v2) 2) (<= (at_gripper ?v0 ?v2) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a112_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a112_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a116_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a11_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a121_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (at_gripper ?v0 ?v2) 3) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a12_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3) (>= (over ?v2 can) 0) (<= (over ?v2 can) 1))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a13_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a1417_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 16)))
  (:action a1417_1
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 16)))
  (:action a1417_2
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 16)))
  (:action a1418_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 16)))
  (:action a1419_2
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 21)))
  (:action a1420_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 6) (increase (total-cost) 21)))
  (:action a1421_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 11)))
  (:action a1421_1
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 11)))
  (:action a1422_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 9) (increase (total-cost) 16)))
  (:action a1422_2
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 16)))
  (:action a1423_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (assign (at_grab_level ?gripper0 can) 11) (increase (total-cost) 26)))
  (:action a1423_1
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 26)))
  (:action a1427_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 3))
    :effect (and (assign (at_grab_level ?gripper0 can) 16) (increase (total-cost) 21)))
  (:action a1428_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (assign (at can ?location0) 16) (increase (total-cost) 21)))
  (:action a1428_1
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (assign (at_grab_level ?gripper0 can) 18) (increase (total-cost) 21)))
  (:action a1429_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 1))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 16)))
  (:action a1429_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a1429_2
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 7)))
  (:action a1431_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 1))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 13)))
  (:action a1432_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 9)))
  (:action a1434_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 8)))
  (:action a1435_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a194_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location1) 1) (increase (total-cost) 6)))
  (:action a196_0
    :parameters (?v0 - location ?v1 - gripper ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (at_gripper ?v1 ?v2) 3) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 11)))
  (:action a1_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a209_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a209_1
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a210_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a240_1
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (assign (at_grab_level ?gripper0 can) 2) (increase (total-cost) 16)))
  (:action a24_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 0) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a269_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a26_1
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 3) (>= (at_gripper ?v0 ?v2) 1) (<= (at_gripper ?v0 ?v2) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a270_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a270_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a271_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 2) (<= (at can ?v2) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a272_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a274_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a296_2
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v0) 3) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a2_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a354_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (not (grasped can)) (increase (total-cost) 10)))
  (:action a367_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 7)))
  (:action a3_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 0) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a3_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a414_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 0) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a415_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a455_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a468_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a469_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a470_0
    :parameters (?gripper0 - gripper ?location0 - location ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 13)))
  (:action a471_0
    :parameters (?gripper0 - gripper ?location0 - location ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a472_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a473_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 9)))
  (:action a474_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 7)))
  (:action a475_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 21)))
  (:action a477_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 3) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a487_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 2) (<= (at can ?v2) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v2) 2) (<= (at_gripper ?v0 ?v2) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a493_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a493_1
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a494_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a495_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a496_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 13)))
  (:action a496_1
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 13)))
  (:action a499_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 2) (<= (at can ?v2) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a4_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a547_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a548_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a5_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 0) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a701_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 2) (<= (at can ?v1) 3) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a706_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 2) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a70_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 2) (>= (over ?v1 can) 0) (<= (over ?v1 can) 2))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a717_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 2) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 8)))
  (:action a71_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 8)))
  (:action a72_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a73_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a73_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a73_2
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a75_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a76_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 1) (>= (over ?v1 can) 0) (<= (over ?v1 can) 2))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a76_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a77_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a78_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a7_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a82_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a888_0
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a890_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a892_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a893_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a894_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 7)))
  (:action a902_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at_gripper ?v1 lightswitch) 2) (<= (at_gripper ?v1 lightswitch) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a90_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 1) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a917_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a919_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 8)))
  (:action a935_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a937_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 9)))
  (:action a937_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 15)))
  (:action a943_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 17)))
  (:action a96_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a96_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
)
