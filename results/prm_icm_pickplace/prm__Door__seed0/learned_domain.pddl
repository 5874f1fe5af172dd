(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3) (>= (over ?v1 can) 0) (<= (over ?v1 can) 1))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a1142_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a1161_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 3))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a1163_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 3))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1164_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 3))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1165_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 3))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 6)))
  (:action a1167_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1169_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1177_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 6)))
  (:action a1262_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (dropped_off) (increase (total-cost) 8)))
  (:action a1265_1
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (grasped can) (locked door) (not (door_collision)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (dropped_off)) (increase (total-cost) 12)))
  (:action a1289_0
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 8)))
  (:action a1290_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a1292_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 6)))
  (:action a1294_0
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1295_1
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 6)))
  (:action a1296_0
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1297_0
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a12_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a1301_0
    :parameters (?gripper0 - gripper)
    :precondition (and (dropped_off) (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_grab_level ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1329_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 2) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 11)))
  (:action a1378_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 3) (= (open ?v0) 0) (= (open door) 0) (>= (over ?v0 can) 1) (<= (over ?v0 can) 2))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 9)))
  (:action a1392_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 21)))
  (:action a1394_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 2) (<= (at_grab_level ?v0 can) 3) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a1396_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 3) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location1) 1) (increase (total-cost) 7)))
  (:action a1398_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 3) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 8)))
  (:action a13_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a13_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a13_2
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 3) (>= (over ?v1 can) 0) (<= (over ?v1 can) 1))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a1402_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1404_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 7)))
  (:action a1405_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 9)))
  (:action a1408_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 lightswitch) 2) (<= (at_gripper ?v0 lightswitch) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1412_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a1414_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 8)))
  (:action a1416_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_gripper ?gripper0 lightswitch) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 7)))
  (:action a1420_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_grab_level ?gripper0 can) 1) (increase (total-cost) 12)))
  (:action a1420_1
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a1422_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 10)))
  (:action a1424_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 activate) 1) (increase (total-cost) 8)))
  (:action a1425_0
    :parameters (?gripper0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a1440_1
    :parameters (?gripper0 - gripper ?location0 - location ?location1 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (increase (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 22)))
  (:action a180_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 1) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (not (grasped can)) (increase (total-cost) 11)))
  (:action a181_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a182_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v2) 1) (<= (at can ?v2) 3) (>= (at_gripper ?v0 ?v2) 0) (<= (at_gripper ?v0 ?v2) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a183_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a184_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a186_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a18_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 3) (>= (over ?v1 can) 0) (<= (over ?v1 can) 1))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a194_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 1) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 7)))
  (:action a195_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 2) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a19_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a226_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a24_1
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a264_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (picked_up can) (increase (total-cost) 7)))
  (:action a2_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (= (over ?v1 can) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3))
    :effect (and (picked_up can) (increase (total-cost) 6)))
  (:action a31_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a35_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a36_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a44_0
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1) (>= (over ?v0 can) 0) (<= (over ?v0 can) 1))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a45_1
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 activate) 1) (increase (total-cost) 6)))
  (:action a46_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 1) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a48_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?v0) 3) (= (open ?v1) 0) (= (open door) 0) (>= (at_grab_level ?v1 can) 0) (<= (at_grab_level ?v1 can) 2) (>= (over ?v1 can) 0) (<= (over ?v1 can) 1))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a4_1
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a51_0
    :parameters (?gripper0 - gripper ?location0 - location)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (decrease (at_gripper ?gripper0 ?location0) 1) (increase (total-cost) 6)))
  (:action a640_0
    :parameters (?location1 - location ?gripper0 - gripper)
    :precondition (and (grasped can) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0) (= (over ?gripper0 can) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 6)))
  (:action a6_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 3) (>= (at_gripper ?v0 ?v1) 0) (<= (at_gripper ?v0 ?v1) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a769_0
    :parameters (?v0 - location ?v1 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v1 can) 0) (= (open ?v1) 0) (= (open door) 0) (>= (at can ?v0) 1) (<= (at can ?v0) 3) (>= (at_gripper ?v1 ?v0) 2) (<= (at_gripper ?v1 ?v0) 3) (>= (over ?v1 can) 0) (<= (over ?v1 can) 2))
    :effect (and (increase (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a775_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (>= (at_gripper ?v0 ?v1) 2) (<= (at_gripper ?v0 ?v1) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 9)))
  (:action a776_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (at_gripper ?gripper0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a778_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (at_gripper ?gripper0 ?location1) 3) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (increase (over ?gripper0 can) 1) (increase (total-cost) 8)))
  (:action a781_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 7)))
  (:action a82_0
    :parameters (?v0 - location ?v1 - location ?v2 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v2 can) 0) (= (open ?v2) 0) (= (open door) 0) (= (over ?v2 can) 0) (>= (at can ?v1) 1) (<= (at can ?v1) 2) (>= (at_gripper ?v2 ?v1) 1) (<= (at_gripper ?v2 ?v1) 3))
    :effect (and (decrease (at can ?v0) 1) (increase (total-cost) 6)))
  (:action a8_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a955_0
    :parameters (?v0 - gripper)
    :precondition (and (grasped can) (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (= (at_grab_level ?v0 can) 0) (= (open ?v0) 0) (= (open door) 0) (= (over ?v0 can) 0))
    :effect (and (not (grasped can)) (increase (total-cost) 6)))
  (:action a956_2
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a956_3
    :parameters (?v0 - gripper)
    :precondition (and (locked door) (not (door_collision)) (not (grasped can)) (not (light_off)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 9)))
  (:action a957_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (increase (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a958_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 7)))
  (:action a959_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 lightswitch) 1) (increase (total-cost) 6)))
  (:action a961_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 2) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a963_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a964_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v2) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (decrease (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
  (:action a967_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 1) (<= (over ?v0 can) 3))
    :effect (and (decrease (over ?v0 can) 1) (increase (total-cost) 6)))
  (:action a969_0
    :parameters (?v0 - gripper ?v1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (light_off)) (not (picked_up can)) (= (at can ?v1) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 0) (<= (over ?v0 can) 2))
    :effect (and (decrease (at_gripper ?v0 activate) 1) (increase (total-cost) 7)))
  (:action a977_0
    :parameters (?gripper0 - gripper ?location1 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?location1) 3) (= (at_grab_level ?gripper0 can) 2) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (decrease (over ?gripper0 can) 1) (increase (total-cost) 6)))
  (:action a985_0
    :parameters (?v0 - gripper ?v1 - location ?v2 - location)
    :precondition (and (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (light_off)) (not (picked_up can)) (= (at can ?v2) 3) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 2) (<= (at_grab_level ?v0 can) 3) (>= (over ?v0 can) 2) (<= (over ?v0 can) 3))
    :effect (and (increase (at_gripper ?v0 ?v1) 1) (increase (total-cost) 6)))
)
