(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a0_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 7)))
  (:action a0_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a0_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 0) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 0) (<= (token_at t ?v0) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a102_1
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a102_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a104_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 7) (increase (total-cost) 16)))
  (:action a108_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 2) (increase (total-cost) 26)))
  (:action a108_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 2) (increase (total-cost) 26)))
  (:action a12_1
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 26)))
  (:action a130_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a130_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a147_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 11)))
  (:action a147_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 11)))
  (:action a161_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 9) (increase (total-cost) 16)))
  (:action a161_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 9) (increase (total-cost) 16)))
  (:action a177_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 26)))
  (:action a178_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 26)))
  (:action a178_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 26)))
  (:action a186_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 16)))
  (:action a186_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 17)))
  (:action a186_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 16)))
  (:action a1_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 3) (increase (total-cost) 16)))
  (:action a221_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 26)))
  (:action a223_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 21)))
  (:action a223_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 21)))
  (:action a275_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 26)))
  (:action a27_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 26)))
  (:action a27_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a27_2
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 26)))
  (:action a27_3
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a29_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 16)))
  (:action a303_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 0) (increase (total-cost) 26)))
  (:action a316_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 26)))
  (:action a342_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 26)))
  (:action a357_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 26)))
  (:action a359_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 12) (increase (total-cost) 21)))
  (:action a359_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 16)))
  (:action a359_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 12) (increase (total-cost) 21)))
  (:action a375_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 26)))
  (:action a387_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 16)))
  (:action a393_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 14) (increase (total-cost) 26)))
  (:action a393_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 19) (increase (total-cost) 16)))
  (:action a393_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 14) (increase (total-cost) 26)))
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
  (:action a412_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 18) (increase (total-cost) 26)))
  (:action a41_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 11)))
  (:action a41_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 16)))
  (:action a41_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 11)))
  (:action a41_3
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a41_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a425_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 15) (increase (total-cost) 16)))
  (:action a425_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 20) (increase (total-cost) 26)))
  (:action a425_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 15) (increase (total-cost) 16)))
  (:action a42_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 26)))
  (:action a43_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a467_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 16) (increase (total-cost) 26)))
  (:action a467_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 21) (increase (total-cost) 26)))
  (:action a467_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 16) (increase (total-cost) 26)))
  (:action a48_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 16)))
  (:action a48_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 16)))
  (:action a48_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a55_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a56_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 16)))
  (:action a56_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 16)))
  (:action a56_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a56_3
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a56_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a57_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 16)))
  (:action a57_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 16)))
  (:action a656_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 1) (increase (total-cost) 26)))
  (:action a656_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 1) (increase (total-cost) 26)))
  (:action a660_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a6_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a74_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a74_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a759_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 26)))
  (:action a769_2
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (token_at t ?location0) 3))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 26)))
  (:action a79_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 6) (increase (total-cost) 16)))
  (:action a79_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 6) (increase (total-cost) 16)))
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
  (:action a82_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 16)))
  (:action a82_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 16)))
  (:action a87_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 7) (increase (total-cost) 16)))
  (:action a87_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a87_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 7) (increase (total-cost) 16)))
  (:action a8_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a8_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a91_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a91_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a9_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 16)))
  (:action a9_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 16)))
)
