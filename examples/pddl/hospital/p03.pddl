; The same hospital with the pharmacy door open; the goal is fresh linen in ward A, the
; medicine in ward B and the robot back in the corridor.
(define (problem hospital-rounds)
  (:domain hospital)
  (:objects corridor pharmacy ward-a ward-b lab - room
            pharmacy-door ward-a-door ward-b-door lab-door - door
            medicine sample linen - item)
  (:init (robot-at corridor) (hand-empty) (open pharmacy-door)
         (connects pharmacy-door corridor pharmacy) (connects pharmacy-door pharmacy corridor)
         (connects ward-a-door corridor ward-a) (connects ward-a-door ward-a corridor)
         (connects ward-b-door corridor ward-b) (connects ward-b-door ward-b corridor)
         (connects lab-door corridor lab) (connects lab-door lab corridor)
         (at medicine pharmacy) (at sample ward-b) (at linen corridor)
         (= (total-cost) 0))
  (:goal (and (at linen ward-a) (at medicine ward-b) (robot-at corridor)))
  (:metric minimize (total-cost)))
