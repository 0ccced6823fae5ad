; the cup starts in the closed crate; it is to go into the closed bin
(define (problem p01) (:domain containers)
  (:objects cup spoon - item crate bin tray - box robot - agent)
  (:init (inside cup crate) (inside spoon tray) (open tray) (reach crate))
  (:goal (and (inside cup bin) (not (open crate)))))
