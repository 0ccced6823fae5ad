; A small household domain: a robot moves between rooms through doors, opens and closes the
; doors, switches lights on and off, and carries one object at a time. Moving needs the door
; between the two rooms to be open; picking up and putting down happen in the robot's room.
; Moving costs 3, everything else 1. Written for obtea's examples and its instruction set
; (instructions/, see the README beside this file).
;
; mutex: robot-at(*)
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types room door light item)
  (:predicates
    (robot-at ?r - room)
    (at ?o - item ?r - room)
    (holding ?o - item)
    (hand-empty)
    (open ?d - door)
    (switched-on ?l - light)
    (connects ?d - door ?from - room ?to - room)
    (light-in ?l - light ?r - room))
  (:functions (total-cost) - number)

  (:action move
    :parameters (?from - room ?to - room ?d - door)
    :precondition (and (robot-at ?from) (connects ?d ?from ?to) (open ?d) (not (= ?from ?to)))
    :effect (and (robot-at ?to)
                 (forall (?r - room) (when (not (= ?r ?to)) (not (robot-at ?r))))
                 (increase (total-cost) 3)))

  (:action open-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-at ?r) (connects ?d ?r ?other) (not (open ?d)))
    :effect (and (open ?d) (increase (total-cost) 1)))

  (:action close-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-at ?r) (connects ?d ?r ?other) (open ?d))
    :effect (and (not (open ?d)) (increase (total-cost) 1)))

  (:action switch-on
    :parameters (?l - light ?r - room)
    :precondition (and (robot-at ?r) (light-in ?l ?r) (not (switched-on ?l)))
    :effect (and (switched-on ?l) (increase (total-cost) 1)))

  (:action switch-off
    :parameters (?l - light ?r - room)
    :precondition (and (robot-at ?r) (light-in ?l ?r) (switched-on ?l))
    :effect (and (not (switched-on ?l)) (increase (total-cost) 1)))

  (:action pick-up
    :parameters (?o - item ?r - room)
    :precondition (and (robot-at ?r) (at ?o ?r) (hand-empty))
    :effect (and (holding ?o) (not (at ?o ?r)) (not (hand-empty)) (increase (total-cost) 1)))

  (:action put-down
    :parameters (?o - item ?r - room)
    :precondition (and (robot-at ?r) (holding ?o))
    :effect (and (at ?o ?r) (hand-empty) (not (holding ?o)) (increase (total-cost) 1)))
)
