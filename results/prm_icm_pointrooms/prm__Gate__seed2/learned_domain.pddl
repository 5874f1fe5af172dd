(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a1000_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 26)))
  (:action a1000_3
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 26)))
  (:action a101_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (not (locked)) (increase (total-cost) 11)))
  (:action a101_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 1) (increase (total-cost) 16)))
  (:action a102_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 ?location0) 9) (increase (total-cost) 16)))
  (:action a102_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 16)))
  (:action a102_2
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (token_at t ?location0) 9) (increase (total-cost) 16)))
  (:action a102_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 16)))
  (:action a102_4
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 16)))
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
  (:action a11_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a11_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a1222_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 16)))
  (:action a130_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 16)))
  (:action a1388_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 6) (increase (total-cost) 16)))
  (:action a1388_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 6) (increase (total-cost) 16)))
  (:action a139_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 21)))
  (:action a139_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 21)))
  (:action a139_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 16)))
  (:action a139_3
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a139_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 2))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 16)))
  (:action a140_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 6)))
  (:action a1487_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (not (locked)) (increase (total-cost) 21)))
  (:action a153_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a153_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a154_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a160_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a160_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a1725_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 16)))
  (:action a177_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a177_1
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 7)))
  (:action a177_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a1815_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 11) (increase (total-cost) 26)))
  (:action a1815_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 11) (increase (total-cost) 26)))
  (:action a1816_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 26)))
  (:action a1816_3
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 26)))
  (:action a18_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a1912_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 26)))
  (:action a1915_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 16)))
  (:action a20_2
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a20_4
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a212_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 0) (increase (total-cost) 21)))
  (:action a2301_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 5) (increase (total-cost) 26)))
  (:action a2301_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 5) (increase (total-cost) 26)))
  (:action a2312_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 26)))
  (:action a2312_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 26)))
  (:action a240_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 26)))
  (:action a240_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a240_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 26)))
  (:action a2550_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 16)))
  (:action a263_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 16)))
  (:action a263_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 16)))
  (:action a267_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 11)))
  (:action a267_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 11)))
  (:action a267_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 11)))
  (:action a267_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 11)))
  (:action a274_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 6)))
  (:action a28_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a28_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a292_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 ?location1) 8) (increase (total-cost) 26)))
  (:action a292_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (token_at t ?location1) 8) (increase (total-cost) 26)))
  (:action a29_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a304_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a304_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a320_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 26)))
  (:action a320_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 2) (increase (total-cost) 16)))
  (:action a320_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 26)))
  (:action a329_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 1))
    :effect (and (assign (at ?v0 button) 3) (increase (total-cost) 16)))
  (:action a345_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 11)))
  (:action a345_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 11)))
  (:action a351_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a37_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 12) (increase (total-cost) 21)))
  (:action a37_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 16)))
  (:action a37_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 6)))
  (:action a37_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 12) (increase (total-cost) 21)))
  (:action a37_4
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 16)))
  (:action a42_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 11)))
  (:action a42_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 6)))
  (:action a42_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 11)))
  (:action a43_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a43_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a446_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 21)))
  (:action a446_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 21)))
  (:action a44_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 16)))
  (:action a44_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 16)))
  (:action a44_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 6)))
  (:action a44_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 16)))
  (:action a44_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 16)))
  (:action a452_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 26)))
  (:action a452_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 26)))
  (:action a45_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a473_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 16)))
  (:action a47_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 16)))
  (:action a47_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 16)))
  (:action a49_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 11)))
  (:action a49_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 11)))
  (:action a56_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 11)))
  (:action a56_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 11)))
  (:action a635_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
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
  (:action a701_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a703_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a712_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 7)))
  (:action a727_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 6)))
  (:action a73_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a871_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a903_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (= (at ?v0 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 26)))
  (:action a903_4
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (= (at ?v1 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 26)))
  (:action a984_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 6)))
)
