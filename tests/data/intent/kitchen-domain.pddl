; A small kitchen for the intent tests: a robot moves items, opens doors, switches lights.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place door light)
  (:predicates
    (robot-at ?p - place)
    (at ?i - item ?p - place)
    (holding ?i - item)
    (hand-empty)
    (open ?d - door)
    (light-on ?l - light))
  (:action go-to
    :parameters (?from - place ?to - place)
    :precondition (robot-at ?from)
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action pick-up
    :parameters (?i - item ?p - place)
    :precondition (and (at ?i ?p) (robot-at ?p) (hand-empty))
    :effect (and (holding ?i) (not (at ?i ?p)) (not (hand-empty))))
  (:action put-down
    :parameters (?i - item ?p - place)
    :precondition (and (holding ?i) (robot-at ?p))
    :effect (and (at ?i ?p) (hand-empty) (not (holding ?i))))
  (:action open-door
    :parameters (?d - door)
    :precondition (and (hand-empty) (not (open ?d)))
    :effect (open ?d))
  (:action close-door
    :parameters (?d - door)
    :precondition (and (hand-empty) (open ?d))
    :effect (not (open ?d)))
  (:action switch-on
    :parameters (?l - light)
    :precondition (not (light-on ?l))
    :effect (light-on ?l))
  (:action switch-off
    :parameters (?l - light)
    :precondition (light-on ?l)
    :effect (not (light-on ?l))))
