; A disjunctive goal with a negation: either b is on a, or c is clear and nothing is held
; while a is not on the table.
(define (problem either-tower)
  (:domain blocksworld)
  (:requirements :strips :typing :action-costs :negative-preconditions :disjunctive-preconditions)
  (:objects a b c - block)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty) (= (total-cost) 0))
  (:goal (or (on b a) (and (clear c) (handempty) (not (ontable a)))))
  (:metric minimize (total-cost)))
