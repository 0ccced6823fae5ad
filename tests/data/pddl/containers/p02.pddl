; the spoon starts in two boxes at once: no at-most-one group holds for it
(define (problem p02) (:domain containers)
  (:objects cup spoon - item crate bin tray - box robot - agent)
  (:init (inside cup crate) (inside spoon tray) (inside spoon bin) (open tray) (reach crate))
  (:goal (and (holding spoon) (inside cup bin))))
