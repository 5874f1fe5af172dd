(define (domain pickplace-learned)
    (:requirements :negative-preconditions :strips :typing)
    (:types
        gripper location - object
    )
    (:constants gripper - gripper activate drop lightswitch pick - location can door - object)
    (:predicates (at ?x0 - object ?x1 - location)  (at_grab_level ?x0 - gripper ?x1 - object)  (at_gripper ?x0 - gripper ?x1 - location)  (door_collision) (dropped_off) (grasped ?x0 - object)  (holding ?x0 - gripper)  (light_off) (locked ?x0 - object)  (open ?x0 - object)  (over ?x0 - gripper ?x1 - object)  (picked_up ?x0 - object))
    (:action drop
        :parameters (?obj - object ?location - location ?gripper - gripper)
        :precondition (and (at_gripper ?gripper ?location) (picked_up ?obj))
        :effect (and (at ?obj ?location) (not (holding ?gripper)) (not (picked_up ?obj)))
    )
     (:action move_to_activate
        :parameters (?from - location ?gripper - gripper)
        :precondition (and (at can ?from) (at_gripper ?gripper ?from) (grasped can) (over ?gripper can) (picked_up can) (not (light_off)) (not (locked door)))
        :effect (and (at_gripper ?gripper activate) (not (at can ?from)) (not (at_gripper ?gripper ?from)))
    )
     (:action move_to_drop
        :parameters (?from - location ?gripper - gripper)
        :precondition (and (at_gripper ?gripper ?from) (grasped can) (over ?gripper can) (picked_up can) (not (light_off)) (not (locked door)))
        :effect (and (at can drop) (at_gripper ?gripper drop) (not (at_gripper ?gripper ?from)))
    )
     (:action move_to_lightswitch
        :parameters (?from - location ?gripper - gripper)
        :precondition (and (at_gripper ?gripper ?from) (locked door) (picked_up can) (not (at can ?from)))
        :effect (and (at_gripper ?gripper lightswitch) (grasped can) (over ?gripper can) (not (at_gripper ?gripper ?from)) (not (light_off)) (not (locked door)))
    )
     (:action move_to_pick
        :parameters (?from - location ?gripper - gripper)
        :precondition (and (at_gripper ?gripper ?from) (grasped can) (over ?gripper can) (picked_up can))
        :effect (and (at can pick) (at_gripper ?gripper pick) (not (at can ?from)) (not (at_gripper ?gripper ?from)))
    )
     (:action pick
        :parameters (?obj - object ?location - location ?gripper - gripper)
        :precondition (and (at ?obj ?location) (at_gripper ?gripper ?location) (not (holding ?gripper)) (not (picked_up ?obj)))
        :effect (and (holding ?gripper) (picked_up ?obj) (not (at ?obj ?location)))
    )
)