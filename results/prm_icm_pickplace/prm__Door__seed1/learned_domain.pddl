(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a103_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1045_0
    :parameters (?gripper0 - gripper ?location0 - location ?location1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a108_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 1) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 1))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 14)))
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
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a116_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a119_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 2) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 10)))
  (:action a11_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1213_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (dropped_off) (increase (total-cost) 21)))
  (:action a1217_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location0) 3) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 1))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 16)))
  (:action a1218_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location0) 3) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 1))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 11)))
  (:action a121_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (at_gripper ?v0 ?v2) 3) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1254_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 6)))
  (:action a1255_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location1) 1) (increase (total-cost) 7)))
  (:action a1256_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 11)))
  (:action a1256_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a12_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a1369_0
    :parameters (?gripper0 - gripper ?location0 - location ?location1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 9)))
  (:action a13_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a1468_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 9)))
  (:action a1468_1
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location1) 1) (increase (total-cost) 6)))
  (:action a1469_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1476_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a1482_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a1491_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (locked door)) (increase (total-cost) 23)))
  (:action a1491_1
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (assign (open door) 19) (increase (total-cost) 23)))
  (:action a1491_3
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 activate) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 23)))
  (:action a1509_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1510_0
    :parameters (?location0 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at can ?location0) 1) (increase (total-cost) 6)))
  (:action a1511_0
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1513_1
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a1525_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (over ?v1 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a1526_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1526_2
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a1528_1
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (over ?v0 can) 0))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a1564_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 7)))
  (:action a1578_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (locked door)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (over ?gripper0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 11)))
  (:action a194_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (at_gripper ?v1 ?v0) 3) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a196_0
    :parameters (?location0 - location ?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at can ?location0) 1) (increase (total-cost) 11)))
  (:action a1_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a209_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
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
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a26_1
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 3) (>= (at_gripper ?v0 ?v2) 1) (<= (at_gripper ?v0 ?v2) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a2_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a359_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a360_2
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 2) (<= (at can ?v2) 3) (>= (at_gripper ?v0 ?v2) 1) (<= (at_gripper ?v0 ?v2) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a373_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a373_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a373_2
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v0) 3) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a391_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a3_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a3_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a407_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a447_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a473_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a4_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a503_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a504_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a5_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a70_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 2) (>= (over ?v1 can) 0) (<= (over ?v1 can) 2))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a718_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (grasped can) (increase (total-cost) 6)))
  (:action a71_0
    :parameters (?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 6)))
  (:action a72_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a73_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a73_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 7)))
  (:action a73_2
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a75_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a76_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 2) (>= (over ?v1 can) 0) (<= (over ?v1 can) 2))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a76_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a77_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a78_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a7_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a823_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 2) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 7)))
  (:action a827_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a828_2
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a82_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a84_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 1) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 12)))
  (:action a85_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 2))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a90_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?v0 ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 1) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a96_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a96_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
)
