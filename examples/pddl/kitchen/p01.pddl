; The robot waits in the hallway with an empty hand. The kitchen door (hallway-kitchen) is
; open, the pantry door (kitchen-pantry) and the back door (kitchen-garden) are closed; all
; lights are off. Milk and bread are in the pantry, an apple and a mug in the kitchen, the
; keys in the hallway, a watering can in the garden. The goal is one the instructions of
; instructions/ replace.
(define (problem kitchen-morning)
  (:domain kitchen)
  (:objects hallway kitchen pantry garden - room
            kitchen-door pantry-door back-door - door
            kitchen-light pantry-light hallway-light - light
            milk bread apple mug keys watering-can - item)
  (:init (robot-at hallway) (hand-empty) (open kitchen-door)
         (connects kitchen-door hallway kitchen) (connects kitchen-door kitchen hallway)
         (connects pantry-door kitchen pantry) (connects pantry-door pantry kitchen)
         (connects back-door kitchen garden) (connects back-door garden kitchen)
         (light-in kitchen-light kitchen) (light-in pantry-light pantry)
         (light-in hallway-light hallway)
         (at milk pantry) (at bread pantry) (at apple kitchen) (at mug kitchen)
         (at keys hallway) (at watering-can garden)
         (= (total-cost) 0))
  (:goal (and (at milk kitchen) (not (open pantry-door))))
  (:metric minimize (total-cost)))
