(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a0_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a0_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 0) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 0) (<= (token_at t ?v0) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a1042_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 16)))
  (:action a1042_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 26)))
  (:action a1042_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 2) (increase (total-cost) 16)))
  (:action a1042_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 16)))
  (:action a1042_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 26)))
  (:action a1044_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 26)))
  (:action a1044_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 26)))
  (:action a1073_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 21)))
  (:action a1073_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 21)))
  (:action a109_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 16)))
  (:action a1108_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 26)))
  (:action a1108_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 26)))
  (:action a110_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 11)))
  (:action a110_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 11)))
  (:action a120_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 11)))
  (:action a120_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 11)))
  (:action a1261_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 15) (increase (total-cost) 26)))
  (:action a1261_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 15) (increase (total-cost) 26)))
  (:action a127_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 16)))
  (:action a127_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 0) (increase (total-cost) 16)))
  (:action a127_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 16)))
  (:action a129_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 12) (increase (total-cost) 26)))
  (:action a129_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 1))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a129_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 12) (increase (total-cost) 26)))
  (:action a130_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 26)))
  (:action a130_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 26)))
  (:action a133_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 1) (increase (total-cost) 16)))
  (:action a135_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 16)))
  (:action a135_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 16)))
  (:action a1424_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a143_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 26)))
  (:action a143_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 16)))
  (:action a143_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 16)))
  (:action a143_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 26)))
  (:action a143_4
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 16)))
  (:action a145_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a146_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 7)))
  (:action a154_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (= (at ?v0 ?v1) 3) (= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a1562_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 16)))
  (:action a1562_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 16)))
  (:action a1648_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 5) (increase (total-cost) 26)))
  (:action a1648_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 5) (increase (total-cost) 26)))
  (:action a1652_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 26)))
  (:action a168_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 16)))
  (:action a168_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 6)))
  (:action a168_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 16)))
  (:action a1720_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 6)))
  (:action a193_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a193_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a200_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 11)))
  (:action a200_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 6)))
  (:action a200_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 11)))
  (:action a205_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 11)))
  (:action a205_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 16)))
  (:action a205_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 11)))
  (:action a214_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 11)))
  (:action a214_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 11)))
  (:action a224_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 7) (increase (total-cost) 6)))
  (:action a2537_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 16) (increase (total-cost) 16)))
  (:action a2537_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 16) (increase (total-cost) 16)))
  (:action a2777_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 26)))
  (:action a2777_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 26)))
  (:action a27_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 6)))
  (:action a27_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a27_3
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a283_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 13) (increase (total-cost) 21)))
  (:action a283_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 13) (increase (total-cost) 21)))
  (:action a285_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 8) (increase (total-cost) 16)))
  (:action a295_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 21)))
  (:action a295_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 16)))
  (:action a295_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 21)))
  (:action a29_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a311_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 6)))
  (:action a316_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a32_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 11)))
  (:action a32_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 11)))
  (:action a335_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 11)))
  (:action a335_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 11)))
  (:action a381_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 16)))
  (:action a44_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a44_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a44_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a48_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a48_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a493_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a493_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a509_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a527_1
    :parameters (?robot0 - robot ?location1 - location ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 0) (increase (total-cost) 21)))
  (:action a527_3
    :parameters (?location1 - location ?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 0) (increase (total-cost) 21)))
  (:action a55_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 11)))
  (:action a55_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a55_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 11)))
  (:action a56_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a56_1
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a56_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a618_0
    :parameters ()
    :precondition (and (holding t) (locked))
    :effect (and (not (locked)) (increase (total-cost) 31)))
  (:action a618_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 31)))
  (:action a64_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a64_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a67_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a67_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a705_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a750_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 16)))
  (:action a750_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a750_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 16)))
  (:action a751_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 26)))
  (:action a751_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 26)))
  (:action a752_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (= (at ?v0 ?v1) 3) (= (at ?v0 button) 3) (= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a78_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 16)))
  (:action a78_1
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 16)))
  (:action a81_2
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 button) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a81_3
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (locked) (= (at ?robot0 button) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a82_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 16)))
  (:action a82_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 6)))
  (:action a82_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 16)))
  (:action a83_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 6)))
  (:action a845_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a87_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 11) (increase (total-cost) 16)))
  (:action a87_3
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 11) (increase (total-cost) 16)))
  (:action a897_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 9) (increase (total-cost) 26)))
  (:action a897_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 9) (increase (total-cost) 26)))
  (:action a932_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a937_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 26)))
  (:action a937_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 26)))
  (:action a937_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 26)))
  (:action a937_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 26)))
  (:action a937_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 26)))
  (:action a953_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a953_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a955_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a95_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a95_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 16)))
  (:action a95_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a95_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 16)))
  (:action a973_4
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a993_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 26)))
)
