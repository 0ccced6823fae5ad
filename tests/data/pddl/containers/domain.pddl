; Objects in boxes, as BEHAVIOR writes them: an object is grasped only when no closed box holds
; it (a negated existential), and going somewhere puts everything else out of reach (a
; conditional delete per object).
(define (domain containers)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions
                 :universal-preconditions :conditional-effects)
  (:types item box agent)
  (:predicates (inside ?o - item ?b - box) (open ?b - box) (holding ?o - item) (handsfull ?a - agent)
               (reach ?x - object))
  (:action navigate_to
    :parameters (?x - object ?a - agent)
    :precondition (not (reach ?x))
    :effect (and (reach ?x) (forall (?y - object) (when (and (reach ?y) (not (= ?y ?x))) (not (reach ?y))))))
  (:action grasp
    :parameters (?o - item ?a - agent)
    :precondition (and (reach ?o) (not (holding ?o)) (not (handsfull ?a))
                       (not (exists (?b - box) (and (inside ?o ?b) (not (open ?b))))))
    :effect (and (holding ?o) (handsfull ?a) (forall (?b - box) (not (inside ?o ?b)))))
  (:action place_inside
    :parameters (?o - item ?b - box ?a - agent)
    :precondition (and (holding ?o) (reach ?b) (open ?b))
    :effect (and (inside ?o ?b) (not (holding ?o)) (not (handsfull ?a))))
  (:action open
    :parameters (?b - box ?a - agent)
    :precondition (and (reach ?b) (not (open ?b)) (not (handsfull ?a)))
    :effect (open ?b))
  (:action close
    :parameters (?b - box ?a - agent)
    :precondition (and (reach ?b) (open ?b) (not (handsfull ?a)))
    :effect (not (open ?b))))
