(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a1003_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 15) (increase (total-cost) 26)))
  (:action a1003_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 15) (increase (total-cost) 26)))
  (:action a100_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 11)))
  (:action a100_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a100_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 11)))
  (:action a105_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 1) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 16)))
  (:action a105_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 1) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 16)))
  (:action a1089_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 16)))
  (:action a113_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 16)))
  (:action a113_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 6)))
  (:action a113_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 16)))
  (:action a114_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 16)))
  (:action a114_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 16)))
  (:action a11_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a136_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 9) (increase (total-cost) 16)))
  (:action a136_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 9) (increase (total-cost) 16)))
  (:action a140_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location0) 5) (increase (total-cost) 26)))
  (:action a140_1
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location0) 5) (increase (total-cost) 26)))
  (:action a179_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a181_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 21)))
  (:action a181_1
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 21)))
  (:action a183_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 16)))
  (:action a23_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 16)))
  (:action a23_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 16)))
  (:action a264_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 11)))
  (:action a264_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 11)))
  (:action a282_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a292_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 21)))
  (:action a292_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 21)))
  (:action a296_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 16)))
  (:action a296_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 16)))
  (:action a2_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 0) (increase (total-cost) 21)))
  (:action a2_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 0) (increase (total-cost) 21)))
  (:action a2_3
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a2_4
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a326_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a341_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 6)))
  (:action a354_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 16)))
  (:action a356_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 26)))
  (:action a368_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 6)))
  (:action a38_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 11)))
  (:action a38_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 11)))
  (:action a41_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a42_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a460_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 26)))
  (:action a462_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 18) (increase (total-cost) 26)))
  (:action a50_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 26)))
  (:action a50_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 26)))
  (:action a54_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 21)))
  (:action a54_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 21)))
  (:action a56_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 21)))
  (:action a56_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 11)))
  (:action a56_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 21)))
  (:action a56_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 11)))
  (:action a63_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 1) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 21)))
  (:action a63_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 1) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 21)))
  (:action a64_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 11)))
  (:action a64_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 11)))
  (:action a65_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 6)))
  (:action a66_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 6)))
  (:action a68_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 16)))
  (:action a68_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 16)))
  (:action a695_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 6)))
  (:action a6_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 6)))
  (:action a6_1
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a6_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a722_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 21)))
  (:action a722_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 21)))
  (:action a770_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 0) (increase (total-cost) 16)))
  (:action a7_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 16)))
  (:action a7_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 16)))
  (:action a815_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a82_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 11)))
  (:action a82_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a82_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 11)))
  (:action a868_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 26)))
  (:action a874_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 16) (increase (total-cost) 16)))
  (:action a874_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 16) (increase (total-cost) 16)))
  (:action a8_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a8_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a91_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 2) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 2))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 11)))
  (:action a91_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 2) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 2))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 11)))
  (:action a99_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 11)))
  (:action a99_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 11)))
  (:action a9_4
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
)
