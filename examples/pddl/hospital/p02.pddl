; The same hospital; the goal is the sample from ward B in the lab and the ward B door closed
; again behind the robot.
(define (problem hospital-sample)
  (:domain hospital)
  (:objects corridor pharmacy ward-a ward-b lab - room
            pharmacy-door ward-a-door ward-b-door lab-door - door
            medicine sample linen - item)
  (:init (robot-at corridor) (hand-empty)
         (connects pharmacy-door corridor pharmacy) (connects pharmacy-door pharmacy corridor)
         (connects ward-a-door corridor ward-a) (connects ward-a-door ward-a corridor)
         (connects ward-b-door corridor ward-b) (connects ward-b-door ward-b corridor)
         (connects lab-door corridor lab) (connects lab-door lab corridor)
         (at medicine pharmacy) (at sample ward-b) (at linen corridor)
         (= (total-cost) 0))
  (:goal (and (at sample lab) (not (open ward-b-door))))
  (:metric minimize (total-cost)))
