(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a18_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a18_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a18_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a1_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a1_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a24_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a26_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a26_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a2_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a2_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 1) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 1) (<= (token_at t ?v0) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
)
