; Travelling between cities: walking is free under the total-cost metric (no increase),
; a flight costs 2, driving costs the road's distance. A tour marks every neighbour visited
; (a conditional effect); a report needs every city visited or an airport (a universal
; precondition) and some airport visited (an existential one).
(define (domain travel)
  (:requirements :typing :action-costs :conditional-effects :universal-preconditions
                 :existential-preconditions :disjunctive-preconditions)
  (:types city)
  (:predicates (at ?c - city) (road ?a ?b - city) (airport ?c - city) (visited ?c - city)
               (reported))
  (:functions (total-cost) - number (distance ?a ?b - city) - number)
  (:action walk
    :parameters (?a ?b - city)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (visited ?b)))
  (:action fly
    :parameters (?a ?b - city)
    :precondition (and (at ?a) (airport ?a) (airport ?b) (not (= ?a ?b)))
    :effect (and (not (at ?a)) (at ?b) (visited ?b) (increase (total-cost) 2)))
  (:action drive
    :parameters (?a ?b - city)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (visited ?b) (increase (total-cost) (distance ?a ?b))))
  (:action tour
    :parameters (?a - city)
    :precondition (at ?a)
    :effect (and (forall (?c - city) (when (road ?a ?c) (visited ?c))) (increase (total-cost) 1)))
  (:action report
    :parameters ()
    :precondition (and (forall (?c - city) (or (visited ?c) (airport ?c)))
                       (exists (?c - city) (and (airport ?c) (visited ?c))))
    :effect (reported)))
