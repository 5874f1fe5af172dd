(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a101_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 21)))
  (:action a101_1
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 21)))
  (:action a102_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 16)))
  (:action a111_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 21)))
  (:action a111_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 21)))
  (:action a113_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 9) (increase (total-cost) 26)))
  (:action a113_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 9) (increase (total-cost) 26)))
  (:action a115_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 21)))
  (:action a115_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 21)))
  (:action a11_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a185_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a185_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 16)))
  (:action a185_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a210_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 26)))
  (:action a23_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 21)))
  (:action a23_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 21)))
  (:action a257_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 6)))
  (:action a291_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 26)))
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
  (:action a333_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 10) (increase (total-cost) 11)))
  (:action a333_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 10) (increase (total-cost) 11)))
  (:action a350_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 6)))
  (:action a353_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 13) (increase (total-cost) 26)))
  (:action a353_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 18) (increase (total-cost) 26)))
  (:action a353_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 13) (increase (total-cost) 26)))
  (:action a356_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 16) (increase (total-cost) 26)))
  (:action a356_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 21) (increase (total-cost) 26)))
  (:action a356_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 16) (increase (total-cost) 26)))
  (:action a361_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 26)))
  (:action a362_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 26)))
  (:action a378_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 19) (increase (total-cost) 26)))
  (:action a38_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location1) 7) (increase (total-cost) 16)))
  (:action a38_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location1) 7) (increase (total-cost) 16)))
  (:action a399_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 15) (increase (total-cost) 26)))
  (:action a399_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 15) (increase (total-cost) 26)))
  (:action a41_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a42_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a437_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 16)))
  (:action a439_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 20) (increase (total-cost) 26)))
  (:action a482_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 26)))
  (:action a48_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 2) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 16)))
  (:action a506_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 26)))
  (:action a50_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 26)))
  (:action a50_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 26)))
  (:action a525_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 14) (increase (total-cost) 16)))
  (:action a525_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 14) (increase (total-cost) 16)))
  (:action a53_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 11)))
  (:action a53_3
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 11)))
  (:action a54_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 11)))
  (:action a54_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 11)))
  (:action a561_1
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (token_at t ?location0) 3))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 16)))
  (:action a56_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 21)))
  (:action a56_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 16)))
  (:action a56_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 21)))
  (:action a56_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 16)))
  (:action a633_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 1) (increase (total-cost) 21)))
  (:action a633_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 1) (increase (total-cost) 21)))
  (:action a63_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 1) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 26)))
  (:action a63_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 1) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 26)))
  (:action a64_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 17)))
  (:action a64_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 17)))
  (:action a65_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 16)))
  (:action a66_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 26)))
  (:action a68_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 16)))
  (:action a68_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 16)))
  (:action a6_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 16)))
  (:action a6_1
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a6_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a78_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 2) (increase (total-cost) 16)))
  (:action a7_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 16)))
  (:action a7_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 16)))
  (:action a82_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 11)))
  (:action a82_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 26)))
  (:action a82_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 11)))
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
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 16)))
  (:action a91_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 2) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 2))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 16)))
  (:action a95_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 11)))
  (:action a95_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 11)))
  (:action a95_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 11)))
  (:action a95_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 11)))
  (:action a9_4
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
)
