; A hospital delivery robot: it carries one item at a time between rooms joined by doors.
; Moving needs the door between the two rooms to be open; a robot opens a door from either
; side. Picking up and handing over happen in the robot's room. Moving costs 2, everything
; else 1. Written for obtea's failure and tree-size measurements (benchmarks/robot_failures.py,
; benchmarks/tree_size.py), where a door that sticks is a transient failure of open-door.
;
; mutex: robot-at(*)
(define (domain hospital)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types room door item)
  (:predicates
    (robot-at ?r - room)
    (at ?o - item ?r - room)
    (holding ?o - item)
    (hand-empty)
    (open ?d - door)
    (connects ?d - door ?from - room ?to - room))
  (:functions (total-cost) - number)

  (:action move
    :parameters (?from - room ?to - room ?d - door)
    :precondition (and (robot-at ?from) (connects ?d ?from ?to) (open ?d) (not (= ?from ?to)))
    :effect (and (robot-at ?to)
                 (forall (?r - room) (when (not (= ?r ?to)) (not (robot-at ?r))))
                 (increase (total-cost) 2)))

  (:action open-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-at ?r) (connects ?d ?r ?other) (not (open ?d)))
    :effect (and (open ?d) (increase (total-cost) 1)))

  (:action close-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-at ?r) (connects ?d ?r ?other) (open ?d))
    :effect (and (not (open ?d)) (increase (total-cost) 1)))

  (:action pick-up
    :parameters (?o - item ?r - room)
    :precondition (and (robot-at ?r) (at ?o ?r) (hand-empty))
    :effect (and (holding ?o) (not (at ?o ?r)) (not (hand-empty)) (increase (total-cost) 1)))

  (:action hand-over
    :parameters (?o - item ?r - room)
    :precondition (and (robot-at ?r) (holding ?o))
    :effect (and (at ?o ?r) (hand-empty) (not (holding ?o)) (increase (total-cost) 1)))
)
