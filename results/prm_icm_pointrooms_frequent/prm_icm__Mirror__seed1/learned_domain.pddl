(define (domain pointrooms-imagined)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)
  (:types location - object robot - object token - object)
  (:constants button - location t - token)
  (:predicates (holding ?x0 - token) (locked))
  (:functions (at ?x0 - robot ?x1 - location) (token_at ?x0 - token ?x1 - location) (total-cost))
  (:action a0_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a0_2
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a0_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 0) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 0) (<= (token_at t ?v0) 3))
    :effect (and (increase (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a112_1
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a112_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (increase (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a121_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 14) (increase (total-cost) 26)))
  (:action a121_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 9) (increase (total-cost) 11)))
  (:action a121_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 14) (increase (total-cost) 26)))
  (:action a121_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 9) (increase (total-cost) 11)))
  (:action a12_1
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 3) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 26)))
  (:action a130_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 3) (increase (total-cost) 26)))
  (:action a130_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 10) (increase (total-cost) 16)))
  (:action a130_2
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 3) (increase (total-cost) 26)))
  (:action a152_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 7) (increase (total-cost) 6)))
  (:action a155_0
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v2) 1) (<= (at ?v0 ?v2) 2) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 2))
    :effect (and (assign (at ?v0 ?v1) 2) (increase (total-cost) 21)))
  (:action a155_2
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 1) (<= (at ?v1 ?v2) 2) (>= (token_at t ?v2) 1) (<= (token_at t ?v2) 2))
    :effect (and (assign (token_at t ?v0) 2) (increase (total-cost) 21)))
  (:action a156_1
    :parameters (?v0 - robot ?v1 - location ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 2) (<= (at ?v0 ?v1) 3) (>= (at ?v0 ?v2) 2) (<= (at ?v0 ?v2) 3) (>= (token_at t ?v1) 2) (<= (token_at t ?v1) 3) (>= (token_at t ?v2) 2) (<= (token_at t ?v2) 3))
    :effect (and (assign (at ?v0 button) 5) (increase (total-cost) 16)))
  (:action a174_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 12) (increase (total-cost) 16)))
  (:action a174_3
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 12) (increase (total-cost) 16)))
  (:action a175_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 5) (increase (total-cost) 26)))
  (:action a175_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 5) (increase (total-cost) 26)))
  (:action a187_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 16)))
  (:action a188_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 6) (increase (total-cost) 16)))
  (:action a189_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 8) (increase (total-cost) 6)))
  (:action a190_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 2) (increase (total-cost) 16)))
  (:action a190_3
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 2) (increase (total-cost) 16)))
  (:action a1_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 2) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 2))
    :effect (and (assign (at ?v0 button) 3) (increase (total-cost) 16)))
  (:action a271_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 12) (increase (total-cost) 16)))
  (:action a273_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 5) (increase (total-cost) 26)))
  (:action a273_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location1) 1) (increase (total-cost) 21)))
  (:action a273_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 5) (increase (total-cost) 26)))
  (:action a273_4
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location1) 1) (increase (total-cost) 21)))
  (:action a27_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 26)))
  (:action a27_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 button) 4) (increase (total-cost) 26)))
  (:action a27_2
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 26)))
  (:action a27_3
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 button) 2) (<= (at ?v0 button) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a27_4
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 button) 2) (<= (at ?v1 button) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a29_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 16)))
  (:action a300_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 15) (increase (total-cost) 26)))
  (:action a321_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 16)))
  (:action a321_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 16)))
  (:action a333_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (token_at t ?location0) 2))
    :effect (and (assign (at ?robot0 ?location0) 4) (increase (total-cost) 11)))
  (:action a333_2
    :parameters (?location0 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (token_at t ?location0) 2))
    :effect (and (assign (token_at t ?location0) 4) (increase (total-cost) 11)))
  (:action a342_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 14) (increase (total-cost) 26)))
  (:action a344_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 17) (increase (total-cost) 16)))
  (:action a348_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 16) (increase (total-cost) 26)))
  (:action a348_1
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 16) (increase (total-cost) 26)))
  (:action a355_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (assign (at ?robot0 button) 5) (increase (total-cost) 26)))
  (:action a3_0
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 1) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 1) (<= (token_at t ?v1) 3))
    :effect (and (decrease (at ?v0 ?v1) 1) (increase (total-cost) 11)))
  (:action a3_1
    :parameters (?v0 - location ?v1 - robot)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v0) 1) (<= (at ?v1 ?v0) 3) (>= (token_at t ?v0) 1) (<= (token_at t ?v0) 3))
    :effect (and (decrease (token_at t ?v0) 1) (increase (total-cost) 11)))
  (:action a401_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 20) (increase (total-cost) 26)))
  (:action a40_1
    :parameters (?v0 - robot ?v1 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v0 ?v1) 0) (<= (at ?v0 ?v1) 3) (>= (token_at t ?v1) 0) (<= (token_at t ?v1) 3))
    :effect (and (increase (at ?v0 button) 1) (increase (total-cost) 6)))
  (:action a412_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 16) (increase (total-cost) 26)))
  (:action a413_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 18) (increase (total-cost) 26)))
  (:action a414_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 15) (increase (total-cost) 26)))
  (:action a414_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 15) (increase (total-cost) 26)))
  (:action a41_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 11) (increase (total-cost) 26)))
  (:action a41_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 9) (increase (total-cost) 7)))
  (:action a41_2
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 11) (increase (total-cost) 26)))
  (:action a41_3
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 11)))
  (:action a41_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 11)))
  (:action a42_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 11) (increase (total-cost) 16)))
  (:action a434_1
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location1) 13) (increase (total-cost) 21)))
  (:action a434_4
    :parameters (?location1 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location1) 13) (increase (total-cost) 21)))
  (:action a43_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (increase (at ?robot0 button) 1) (increase (total-cost) 6)))
  (:action a442_2
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 19) (increase (total-cost) 16)))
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
  (:action a515_1
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 21) (increase (total-cost) 26)))
  (:action a55_0
    :parameters (?robot0 - robot)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 button) 13) (increase (total-cost) 6)))
  (:action a56_0
    :parameters (?robot0 - robot ?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (at ?robot0 ?location0) 8) (increase (total-cost) 26)))
  (:action a56_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 8) (increase (total-cost) 26)))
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
    :effect (and (assign (at ?robot0 ?location0) 10) (increase (total-cost) 26)))
  (:action a57_1
    :parameters (?location0 - location)
    :precondition (and (holding t) (not (locked)))
    :effect (and (assign (token_at t ?location0) 10) (increase (total-cost) 26)))
  (:action a747_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (at ?robot0 ?location0) 1) (increase (total-cost) 21)))
  (:action a747_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 2) (= (token_at t ?location1) 2))
    :effect (and (assign (token_at t ?location0) 1) (increase (total-cost) 21)))
  (:action a74_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (at ?robot0 ?location0) 1) (increase (total-cost) 11)))
  (:action a74_2
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location1) 3) (= (token_at t ?location1) 3))
    :effect (and (decrease (token_at t ?location0) 1) (increase (total-cost) 11)))
  (:action a766_0
    :parameters (?robot0 - robot ?location0 - location ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 2) (= (token_at t ?location1) 3))
    :effect (and (assign (at ?robot0 ?location0) 0) (increase (total-cost) 26)))
  (:action a766_3
    :parameters (?location0 - location ?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 ?location0) 2) (= (at ?robot0 ?location1) 3) (= (token_at t ?location0) 2) (= (token_at t ?location1) 3))
    :effect (and (assign (token_at t ?location0) 0) (increase (total-cost) 26)))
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
    :effect (and (increase (at ?robot0 ?location1) 1) (increase (total-cost) 16)))
  (:action a80_2
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 3))
    :effect (and (increase (token_at t ?location1) 1) (increase (total-cost) 16)))
  (:action a82_0
    :parameters (?robot0 - robot ?location1 - location)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (at ?robot0 ?location1) 7) (increase (total-cost) 21)))
  (:action a82_1
    :parameters (?location1 - location ?robot0 - robot)
    :precondition (and (holding t) (not (locked)) (= (at ?robot0 button) 2))
    :effect (and (assign (token_at t ?location1) 7) (increase (total-cost) 21)))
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
    :effect (and (assign (at ?v0 ?v1) 3) (increase (total-cost) 11)))
  (:action a8_1
    :parameters (?v0 - location ?v1 - robot ?v2 - location)
    :precondition (and (holding t) (not (locked)) (>= (at ?v1 ?v2) 0) (<= (at ?v1 ?v2) 3) (>= (token_at t ?v2) 0) (<= (token_at t ?v2) 3))
    :effect (and (assign (token_at t ?v0) 3) (increase (total-cost) 11)))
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
