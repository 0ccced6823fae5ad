; A greenhouse: a robot walks between the greenhouse's zones, carries one pot at a time between
; benches, waters pots, opens and closes vents, switches lamps, and picks ripe fruit into
; crates. Walking costs 2, everything else 1. Written after the intent mechanisms as a domain
; nothing else in obtea has seen, to measure the instruction reading on it without a lexicon
; (instructions/, see docs/INTENT.md).
(define (domain greenhouse)
  (:requirements :strips :typing :negative-preconditions :action-costs)
  (:types zone pot bench vent lamp crate fruit)
  (:predicates
    (robot-at ?z - zone)
    (bench-in ?b - bench ?z - zone)
    (pot-on ?p - pot ?b - bench)
    (holding-pot ?p - pot)
    (hands-empty)
    (watered ?p - pot)
    (vent-in ?v - vent ?z - zone)
    (vent-open ?v - vent)
    (lamp-in ?l - lamp ?z - zone)
    (lamp-lit ?l - lamp)
    (crate-in ?c - crate ?z - zone)
    (growing-in ?f - fruit ?z - zone)
    (fruit-in ?f - fruit ?c - crate))
  (:functions (total-cost) - number)

  (:action walk
    :parameters (?from - zone ?to - zone)
    :precondition (robot-at ?from)
    :effect (and (robot-at ?to) (not (robot-at ?from)) (increase (total-cost) 2)))

  (:action lift-pot
    :parameters (?p - pot ?b - bench ?z - zone)
    :precondition (and (robot-at ?z) (bench-in ?b ?z) (pot-on ?p ?b) (hands-empty))
    :effect (and (holding-pot ?p) (not (pot-on ?p ?b)) (not (hands-empty)) (increase (total-cost) 1)))

  (:action set-down-pot
    :parameters (?p - pot ?b - bench ?z - zone)
    :precondition (and (robot-at ?z) (bench-in ?b ?z) (holding-pot ?p))
    :effect (and (pot-on ?p ?b) (hands-empty) (not (holding-pot ?p)) (increase (total-cost) 1)))

  (:action water
    :parameters (?p - pot ?b - bench ?z - zone)
    :precondition (and (robot-at ?z) (bench-in ?b ?z) (pot-on ?p ?b) (not (watered ?p)))
    :effect (and (watered ?p) (increase (total-cost) 1)))

  (:action open-vent
    :parameters (?v - vent ?z - zone)
    :precondition (and (robot-at ?z) (vent-in ?v ?z) (not (vent-open ?v)))
    :effect (and (vent-open ?v) (increase (total-cost) 1)))

  (:action close-vent
    :parameters (?v - vent ?z - zone)
    :precondition (and (robot-at ?z) (vent-in ?v ?z) (vent-open ?v))
    :effect (and (not (vent-open ?v)) (increase (total-cost) 1)))

  (:action switch-on-lamp
    :parameters (?l - lamp ?z - zone)
    :precondition (and (robot-at ?z) (lamp-in ?l ?z) (not (lamp-lit ?l)))
    :effect (and (lamp-lit ?l) (increase (total-cost) 1)))

  (:action switch-off-lamp
    :parameters (?l - lamp ?z - zone)
    :precondition (and (robot-at ?z) (lamp-in ?l ?z) (lamp-lit ?l))
    :effect (and (not (lamp-lit ?l)) (increase (total-cost) 1)))

  (:action pick-fruit
    :parameters (?f - fruit ?c - crate ?z - zone)
    :precondition (and (robot-at ?z) (growing-in ?f ?z) (crate-in ?c ?z) (hands-empty))
    :effect (and (fruit-in ?f ?c) (not (growing-in ?f ?z)) (increase (total-cost) 1))))
