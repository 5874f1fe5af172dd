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
  (:action a109_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 button) 1) (increase (total-cost) 16)))
  (:action a110_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 11)))
  (:action a110_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 11)))
  (:action a1122_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (= (at ?v0 ?v1) 3) (= (token_at t ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 1) (increase (total-cost) 21)))
  (:action a1122_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (= (at ?v1 ?v0) 3) (= (token_at t ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 1) (increase (total-cost) 21)))
  (:action a120_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 11)))
  (:action a120_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 11)))
  (:action a127_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 8) (increase (total-cost) 21)))
  (:action a127_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 0) (increase (total-cost) 16)))
  (:action a127_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 8) (increase (total-cost) 21)))
  (:action a1293_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 16)))
  (:action a1293_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 16)))
  (:action a129_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 12) (increase (total-cost) 21)))
  (:action a129_1
    :parameters (?v0 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 1))
    :effect (and (assign (at ?v0 button) 3) (increase (total-cost) 16)))
  (:action a129_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 12) (increase (total-cost) 21)))
  (:action a130_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 7) (increase (total-cost) 16)))
  (:action a130_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 7) (increase (total-cost) 16)))
  (:action a133_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 1) (increase (total-cost) 21)))
  (:action a135_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 9) (increase (total-cost) 11)))
  (:action a135_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 1) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 9) (increase (total-cost) 11)))
  (:action a143_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 27)))
  (:action a143_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 9) (increase (total-cost) 16)))
  (:action a143_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 16)))
  (:action a143_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 27)))
  (:action a143_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 9) (increase (total-cost) 16)))
  (:action a145_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 16)))
  (:action a146_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 16)))
  (:action a155_2
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a170_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 16)))
  (:action a170_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 7)))
  (:action a170_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 16)))
  (:action a1764_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a1784_1
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 26)))
  (:action a1796_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 26)))
  (:action a1796_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 26)))
  (:action a1796_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 26)))
  (:action a1809_0
    :parameters (?robot0 - robot ?location1 - location ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (token_at t ?location0) 2))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 26)))
  (:action a1809_2
    :parameters (?location1 - location ?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (token_at t ?location0) 2))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 26)))
  (:action a1835_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 1) (increase (total-cost) 26)))
  (:action a1835_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 26)))
  (:action a1835_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 1) (increase (total-cost) 26)))
  (:action a184_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v2) 1) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 12)))
  (:action a184_3
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v2) 1) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 12)))
  (:action a1936_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 16)))
  (:action a1936_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 16)))
  (:action a1969_1
    :parameters (?robot0 - robot ?location1 - location ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 26)))
  (:action a1969_2
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?v0 ?v1) 3) (= (token_at t ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 button) 9) (increase (total-cost) 26)))
  (:action a1969_4
    :parameters (?location1 - location ?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 26)))
  (:action a196_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 16)))
  (:action a196_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 16)))
  (:action a203_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 16)))
  (:action a203_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 16)))
  (:action a203_2
    :parameters (?v0 - location)
    :precondition (and (holding t))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 16)))
  (:action a208_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 4) (increase (total-cost) 11)))
  (:action a208_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 16)))
  (:action a208_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 4) (increase (total-cost) 11)))
  (:action a217_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 11)))
  (:action a217_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 11)))
  (:action a227_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 26)))
  (:action a27_0
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 1) (<= (at ?v0 button) 2))
    :effect (and (assign (at ?v0 button) 4) (increase (total-cost) 16)))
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
  (:action a286_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 13) (increase (total-cost) 21)))
  (:action a286_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 13) (increase (total-cost) 21)))
  (:action a288_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 16)))
  (:action a298_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 21)))
  (:action a298_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 16)))
  (:action a298_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 21)))
  (:action a29_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a314_0
    :parameters (?v0 - robot)
    :precondition (and (holding t))
    :effect (and (assign (at ?v0 button) 6) (increase (total-cost) 6)))
  (:action a319_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 16)))
  (:action a319_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 26)))
  (:action a319_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 16)))
  (:action a32_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v2) 0) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 ?v1) 4) (increase (total-cost) 11)))
  (:action a32_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 4) (increase (total-cost) 11)))
  (:action a382_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 16)))
  (:action a39_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a39_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (at ?v1 ?v2) 2) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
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
  (:action a496_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a496_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (decrease (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a510_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a512_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 8) (increase (total-cost) 6)))
  (:action a529_4
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a530_1
    :parameters (?robot0 - robot ?location1 - location ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location1) 0) (increase (total-cost) 21)))
  (:action a530_3
    :parameters (?location1 - location ?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 2) (= (token_at t ?location0) 3) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location1) 0) (increase (total-cost) 21)))
  (:action a55_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 7) (increase (total-cost) 11)))
  (:action a55_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 16)))
  (:action a55_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 7) (increase (total-cost) 11)))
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
  (:action a624_0
    :parameters ()
    :precondition (and (holding t) (locked))
    :effect (and (not (locked)) (increase (total-cost) 21)))
  (:action a624_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 1) (increase (total-cost) 21)))
  (:action a64_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 ?v1) 0) (increase (total-cost) 16)))
  (:action a64_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v1 ?v0) 2) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 2) (<= (token_at t ?v0) 3))
    :effect (and (assign (token_at t ?v0) 0) (increase (total-cost) 16)))
  (:action a67_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a67_1
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a710_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 16)))
  (:action a754_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 0) (<= (at ?v0 button) 1))
    :effect (and (assign (at ?v0 ?v1) 6) (increase (total-cost) 16)))
  (:action a754_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 0))
    :effect (and (assign (at ?robot0 button) 2) (increase (total-cost) 26)))
  (:action a754_2
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 0) (<= (at ?v1 button) 1))
    :effect (and (assign (token_at t ?v0) 6) (increase (total-cost) 16)))
  (:action a755_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 26)))
  (:action a755_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 26)))
  (:action a756_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 3) (increase (total-cost) 16)))
  (:action a756_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 16)))
  (:action a756_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (at ?robot0 button) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 3) (increase (total-cost) 16)))
  (:action a78_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location1) 6) (increase (total-cost) 16)))
  (:action a78_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location1) 6) (increase (total-cost) 16)))
  (:action a813_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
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
    :effect (and (assign (at ?v0 ?v1) 10) (increase (total-cost) 11)))
  (:action a82_2
    :parameters (?v0 - robot)
    :precondition (and (holding t) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a82_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 10) (increase (total-cost) 11)))
  (:action a83_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 3) (increase (total-cost) 16)))
  (:action a87_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 21)))
  (:action a87_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (locked))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 21)))
  (:action a888_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (locked))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 16)))
  (:action a95_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (>= (at ?v0 button) 0) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 5) (increase (total-cost) 16)))
  (:action a95_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (locked) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 26)))
  (:action a95_3
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (>= (at ?v1 button) 0) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 5) (increase (total-cost) 16)))
  (:action a95_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (locked) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 26)))
)
