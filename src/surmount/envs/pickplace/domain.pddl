; The STRIPS domain of the RoboSuite Pick&Place Can task (prior-work-notes §3.4), with the full
; predicate vocabulary of the detector (§3.2) so that every detected state is a state of this domain.
(define (domain pickplace)
  (:requirements :strips :typing :negative-preconditions)
  (:types location gripper) ; and the root type, object
  (:constants can door - object
              pick drop activate lightswitch - location
              gripper - gripper)
  (:predicates
    (at ?obj - object ?loc - location)
    (at_gripper ?g - gripper ?loc - location)
    (grasped ?obj - object)
    (picked_up ?obj - object)
    (holding ?g - gripper) ; it holds an object: one at a time where a task has several
    (over ?g - gripper ?obj - object)
    (at_grab_level ?g - gripper ?obj - object)
    (open ?obj - object) ; the gripper or the door
    (locked ?obj - object)
    (door_collision)
    (dropped_off)
    (light_off))
  (:action move
    :parameters (?from - location ?to - location ?gripper - gripper)
    :precondition (at_gripper ?gripper ?from)
    :effect (and (at_gripper ?gripper ?to) (not (at_gripper ?gripper ?from))))
  (:action pick
    :parameters (?obj - object ?location - location ?gripper - gripper)
    :precondition (and (at ?obj ?location) (at_gripper ?gripper ?location) (not (picked_up ?obj))
                       (not (holding ?gripper)))
    :effect (and (picked_up ?obj) (holding ?gripper) (not (at ?obj ?location))))
  (:action drop
    :parameters (?obj - object ?location - location ?gripper - gripper)
    :precondition (and (picked_up ?obj) (at_gripper ?gripper ?location))
    :effect (and (at ?obj ?location) (not (picked_up ?obj)) (not (holding ?gripper)))))
