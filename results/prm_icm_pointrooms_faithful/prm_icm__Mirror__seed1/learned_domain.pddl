(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a0_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a0_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 0) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 0) (<= (token_at t ?v0) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a10_2
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a10_3
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a27_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a29_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a3_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a3_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 1) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 1) (<= (token_at t ?v0) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a40_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a41_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a41_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a43_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a48_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a56_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a56_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a56_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a74_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a74_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a80_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a80_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a80_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a9_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a9_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
)
