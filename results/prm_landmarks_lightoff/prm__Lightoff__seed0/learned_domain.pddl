(define (domain pickplace-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types gripper - object location - object)
  (:constants activate - location can - object door - object drop - location gripper - gripper lightswitch - location pick - location)
  (:predicates (door_collision) (dropped_off) (grasped ?x0 - object) (light_off) (locked ?x0 - object) (picked_up ?x0 - object))
  (:functions (at ?x0 - object ?x1 - location) (at_grab_level ?x0 - gripper ?x1 - object) (at_gripper ?x0 - gripper ?x1 - location) (open ?x0 - object) (over ?x0 - gripper ?x1 - object) (total-cost))
  (:action a0_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (picked_up can) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (not (picked_up can)) (increase (total-cost) 7)))
  (:action a1_0
    :parameters (?gripper0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (at_grab_level ?gripper0 can) 0) (= (open ?gripper0) 0) (= (open door) 0))
    :effect (and (picked_up can) (increase (total-cost) 7)))
  (:action a2_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 0) (<= (at_grab_level ?v0 can) 1))
    :effect (and (increase (at_grab_level ?v0 can) 1) (increase (total-cost) 6)))
  (:action a3_0
    :parameters (?v0 - gripper)
    :precondition (and (light_off) (locked door) (not (door_collision)) (not (dropped_off)) (not (grasped can)) (not (picked_up can)) (= (open ?v0) 0) (= (open door) 0) (>= (at_grab_level ?v0 can) 1) (<= (at_grab_level ?v0 can) 2))
    :effect (and (decrease (at_grab_level ?v0 can) 1) (increase (total-cost) 13)))
)
