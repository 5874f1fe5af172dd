(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a101_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (not (locked)) (increase (total-cost) 11)))
  (:action a101_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 1) (increase (total-cost) 11)))
  (:action a102_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 ?location0) 9) (increase (total-cost) 26)))
  (:action a102_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 16)))
  (:action a102_2
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (token_at t ?location0) 9) (increase (total-cost) 26)))
  (:action a102_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 16)))
  (:action a102_4
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a103_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 22)))
  (:action a103_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a103_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 22)))
  (:action a1044_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 16)))
  (:action a1153_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 26)))
  (:action a1197_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 6)))
  (:action a11_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a11_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a1300_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a130_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 6)))
  (:action a140_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 21)))
  (:action a140_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 21)))
  (:action a140_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 16)))
  (:action a140_3
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a140_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 2))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 16)))
  (:action a141_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 6)))
  (:action a1443_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (= (at ?v0 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 26)))
  (:action a1443_3
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (= (at ?v1 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 26)))
  (:action a154_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a154_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a155_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a161_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a161_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a168_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 6)))
  (:action a178_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a178_1
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a178_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a18_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a20_2
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a20_4
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a213_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 0) (increase (total-cost) 16)))
  (:action a2181_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a2181_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a2223_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 16) (increase (total-cost) 26)))
  (:action a2223_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 16) (increase (total-cost) 26)))
  (:action a241_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 16)))
  (:action a241_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 8) (increase (total-cost) 6)))
  (:action a241_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 16)))
  (:action a2589_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 15) (increase (total-cost) 26)))
  (:action a2589_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 15) (increase (total-cost) 26)))
  (:action a2645_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 26)))
  (:action a264_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 21)))
  (:action a264_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 21)))
  (:action a2673_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 26)))
  (:action a268_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 16)))
  (:action a268_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 16)))
  (:action a268_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 16)))
  (:action a268_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 16)))
  (:action a2754_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (not (locked)) (increase (total-cost) 31)))
  (:action a2754_3
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 31)))
  (:action a275_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 6)))
  (:action a28_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a28_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a293_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 ?location1) 8) (increase (total-cost) 11)))
  (:action a293_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (token_at t ?location1) 8) (increase (total-cost) 11)))
  (:action a29_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a305_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a305_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a321_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 26)))
  (:action a321_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 2) (increase (total-cost) 26)))
  (:action a321_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 26)))
  (:action a330_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a346_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 11)))
  (:action a346_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 11)))
  (:action a37_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 12) (increase (total-cost) 21)))
  (:action a37_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 11)))
  (:action a37_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 10) (increase (total-cost) 16)))
  (:action a37_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 12) (increase (total-cost) 21)))
  (:action a37_4
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 11)))
  (:action a42_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 16)))
  (:action a42_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a42_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 16)))
  (:action a43_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a43_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a447_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 21)))
  (:action a447_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 21)))
  (:action a44_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 11)))
  (:action a44_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a44_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 12) (increase (total-cost) 6)))
  (:action a44_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 11)))
  (:action a44_4
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a453_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 26)))
  (:action a453_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 26)))
  (:action a45_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a474_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 7) (increase (total-cost) 6)))
  (:action a47_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 11) (increase (total-cost) 16)))
  (:action a47_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 11) (increase (total-cost) 16)))
  (:action a49_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 11)))
  (:action a49_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 11)))
  (:action a637_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 6)))
  (:action a64_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 16)))
  (:action a64_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 6)))
  (:action a64_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 16)))
  (:action a69_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 21)))
  (:action a69_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 21)))
  (:action a6_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a6_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a709_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a718_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 7)))
  (:action a734_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 7) (increase (total-cost) 6)))
  (:action a73_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a786_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 16)))
  (:action a786_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 16)))
  (:action a786_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 16)))
)
