; Reverse a tower of four blocks: a on b on c on d becomes d on c on b on a.
(define (problem reverse-four)
  (:domain blocksworld)
  (:objects a b c d - block)
  (:init (on a b) (on b c) (on c d) (ontable d) (clear a) (handempty) (= (total-cost) 0))
  (:goal (and (on d c) (on c b) (on b a)))
  (:metric minimize (total-cost)))
