(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a0_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a0_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 0) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 0) (<= (token_at t ?v0) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a109_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a1460_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 21)))
  (:action a1460_3
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 21)))
  (:action a155_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a1620_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 16)))
  (:action a27_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a27_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a29_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a39_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a39_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a42_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (= (at ?v0 ?v1) 3) (= (token_at t ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a44_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a44_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a44_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a48_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a48_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a494_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a494_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a56_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a56_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a56_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a623_0
    :parameters ()
    :precondition (and (holding t) (locked))
    :effect (and (not (locked)) (increase (total-cost) 16)))
  (:action a67_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a67_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a7_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a81_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 button) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a81_1
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (locked) (= (at ?robot0 button) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
)
