; A gripper-style domain: a robot with grippers carries balls between connected rooms.
; Moving costs 3, picking and dropping 1. A broken gripper cannot pick (a static negative
; precondition); moving makes the robot leave every other room (a forall effect with an
; inequality condition, flattened by grounding). Written for obtea's examples.
;
; mutex: at-robby(*)
(define (domain gripper-costs)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types room ball gripper)
  (:predicates
    (at-robby ?r - room)
    (at ?b - ball ?r - room)
    (carry ?b - ball ?g - gripper)
    (free ?g - gripper)
    (broken ?g - gripper)
    (connected ?from - room ?to - room))
  (:functions (total-cost) - number)

  (:action move
    :parameters (?from - room ?to - room)
    :precondition (and (at-robby ?from) (connected ?from ?to) (not (= ?from ?to)))
    :effect (and (at-robby ?to)
                 (forall (?r - room) (when (not (= ?r ?to)) (not (at-robby ?r))))
                 (increase (total-cost) 3)))

  (:action pick
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g) (not (broken ?g)))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g))
                 (increase (total-cost) 1)))

  (:action drop
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g))
                 (increase (total-cost) 1)))
)
