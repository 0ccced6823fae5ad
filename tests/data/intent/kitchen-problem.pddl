(define (problem kitchen-1)
  (:domain kitchen)
  (:objects
    kitchen pantry dining-room - place
    milk bread cereal-box - item
    pantry-door back-door - door
    ceiling-light - light)
  (:init (robot-at kitchen) (hand-empty) (at milk pantry) (at bread kitchen) (at cereal-box pantry)
         (open pantry-door) (light-on ceiling-light))
  (:goal (at milk kitchen)))
