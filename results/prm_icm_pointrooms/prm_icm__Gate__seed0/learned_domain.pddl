(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a100_0
    :parameters ()
    :precondition (and (holding t) (locked))
    :effect (and (not (locked)) (increase (total-cost) 31)))
  (:action a100_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 16)))
  (:action a100_3
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 31)))
  (:action a100_5
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 16)))
  (:action a1012_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 21)))
  (:action a1012_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 21)))
  (:action a1067_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 1))
    :effect (and (assign (at ?v0 ?v1) 11) (increase (total-cost) 26)))
  (:action a1067_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 1))
    :effect (and (assign (token_at t ?v0) 11) (increase (total-cost) 26)))
  (:action a108_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 13) (increase (total-cost) 21)))
  (:action a108_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 13) (increase (total-cost) 21)))
  (:action a109_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a10_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a10_2
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a10_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a11_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a124_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 11)))
  (:action a124_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 11)))
  (:action a125_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (= (at ?v0 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 21)))
  (:action a125_3
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (= (at ?v1 ?v2) 3) (= (token_at t ?v2) 3) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 21)))
  (:action a12_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 16)))
  (:action a12_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 6)))
  (:action a12_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 16)))
  (:action a1398_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 16) (increase (total-cost) 26)))
  (:action a1398_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 16) (increase (total-cost) 26)))
  (:action a1451_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 6)))
  (:action a147_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 26)))
  (:action a147_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 26)))
  (:action a152_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a154_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 21)))
  (:action a154_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 21)))
  (:action a1567_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 26)))
  (:action a157_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 16)))
  (:action a157_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 11)))
  (:action a157_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 16)))
  (:action a157_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 11)))
  (:action a160_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 6)))
  (:action a1613_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a161_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a166_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 16)))
  (:action a166_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 16)))
  (:action a175_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 11) (increase (total-cost) 11)))
  (:action a175_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 11) (increase (total-cost) 11)))
  (:action a194_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a194_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a2262_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 21)))
  (:action a2262_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 21)))
  (:action a2262_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 21)))
  (:action a2262_3
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 21)))
  (:action a22_4
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a2345_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 15) (increase (total-cost) 26)))
  (:action a2345_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 15) (increase (total-cost) 26)))
  (:action a2587_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 26)))
  (:action a2587_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 26)))
  (:action a2_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a2_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a31_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a329_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 16)))
  (:action a329_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 16)))
  (:action a32_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 6)))
  (:action a331_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 6)))
  (:action a349_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 26)))
  (:action a35_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 11)))
  (:action a35_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 2) (increase (total-cost) 16)))
  (:action a35_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 11)))
  (:action a370_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 26)))
  (:action a370_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 26)))
  (:action a38_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a38_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a402_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 6)))
  (:action a40_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 12) (increase (total-cost) 26)))
  (:action a40_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 12) (increase (total-cost) 26)))
  (:action a43_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (= (at ?v0 ?v1) 3) (= (at ?v0 button) 3) (= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a43_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (= (at ?v1 ?v0) 3) (= (at ?v1 button) 3) (= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a44_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 16)))
  (:action a44_3
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 0) (increase (total-cost) 21)))
  (:action a44_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 16)))
  (:action a45_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a46_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 21)))
  (:action a46_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 21)))
  (:action a47_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 26)))
  (:action a47_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 26)))
  (:action a47_3
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a48_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a51_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 1) (increase (total-cost) 11)))
  (:action a52_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 11)))
  (:action a52_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 16)))
  (:action a52_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 11)))
  (:action a52_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 16)))
  (:action a548_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 21)))
  (:action a548_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 21)))
  (:action a54_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 11)))
  (:action a54_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 11)))
  (:action a551_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 21)))
  (:action a551_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 21)))
  (:action a553_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 6) (increase (total-cost) 26)))
  (:action a553_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 6) (increase (total-cost) 26)))
  (:action a55_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a55_1
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a55_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a661_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a67_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 6)))
  (:action a68_3
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a68_4
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a723_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 6)))
  (:action a736_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 16)))
  (:action a736_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 2))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 16)))
  (:action a738_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 21)))
  (:action a738_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 21)))
  (:action a73_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 11)))
  (:action a73_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 16)))
  (:action a73_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 11)))
  (:action a73_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 16)))
  (:action a741_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 14) (increase (total-cost) 26)))
  (:action a741_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 14) (increase (total-cost) 26)))
  (:action a772_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (at ?robot0 ?location0) 5) (increase (total-cost) 21)))
  (:action a772_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (token_at t ?location0) 5) (increase (total-cost) 21)))
  (:action a851_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 16)))
  (:action a8_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a8_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a907_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a943_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 6) (increase (total-cost) 11)))
  (:action a943_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 6) (increase (total-cost) 11)))
  (:action a946_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 1) (= (token_at t ?location1) 1))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 26)))
  (:action a9_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 16)))
  (:action a9_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 16)))
  (:action a9_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 16)))
)
