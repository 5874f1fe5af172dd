(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a102_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a140_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a140_1
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a140_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 2))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a154_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a154_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a161_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a161_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a18_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a20_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a20_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a29_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a344_0
    :parameters ()
    :precondition (and (holding t) (locked))
    :effect (and (not (locked)) (increase (total-cost) 16)))
  (:action a43_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a43_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a6_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a6_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a73_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
)
