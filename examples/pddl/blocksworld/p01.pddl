; The Sussman anomaly: C is on A; build the tower A on B on C.
(define (problem sussman)
  (:domain blocksworld)
  (:objects a b c - block)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty) (= (total-cost) 0))
  (:goal (and (on a b) (on b c)))
  (:metric minimize (total-cost)))
