(define (problem greenhouse-morning) (:domain greenhouse)
  (:objects
    west-wing east-wing potting-shed - zone
    fern-pot basil-pot orchid-pot cactus-pot - pot
    west-bench east-bench potting-bench - bench
    roof-vent side-vent - vent
    grow-lamp heat-lamp - lamp
    harvest-crate - crate
    tomato pepper - fruit)
  (:init
    (robot-at potting-shed) (hands-empty)
    (bench-in west-bench west-wing) (bench-in east-bench east-wing) (bench-in potting-bench potting-shed)
    (pot-on fern-pot west-bench) (pot-on basil-pot west-bench) (pot-on orchid-pot potting-bench)
    (pot-on cactus-pot potting-bench)
    (vent-in roof-vent east-wing) (vent-in side-vent west-wing) (vent-open side-vent)
    (lamp-in grow-lamp west-wing) (lamp-in heat-lamp potting-shed) (lamp-lit heat-lamp)
    (crate-in harvest-crate east-wing) (growing-in tomato east-wing) (growing-in pepper east-wing)
    (= (total-cost) 0))
  (:goal (vent-open roof-vent))
  (:metric minimize (total-cost)))
