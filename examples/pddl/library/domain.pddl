; A lending library: a robot moves between the library's rooms through doors, opens and closes
; the doors, carries one book at a time, shelves books, hands them to people and takes them
; back, drops them in the returns bin, and switches reading lamps on and off. Moving costs 2,
; everything else 1. Written as a domain nothing else in obtea has seen, to measure the
; instruction reading on it without a lexicon (instructions/, see docs/INTENT.md).
(define (domain library)
  (:requirements :strips :typing :negative-preconditions :action-costs)
  (:types room door book shelf person lamp bin)
  (:predicates
    (robot-in ?r - room)
    (door-between ?d - door ?a - room ?b - room)
    (door-open ?d - door)
    (book-in ?b - book ?r - room)
    (carrying ?b - book)
    (hands-free)
    (shelved ?b - book ?s - shelf)
    (shelf-in ?s - shelf ?r - room)
    (lent-to ?b - book ?p - person)
    (person-in ?p - person ?r - room)
    (returned ?b - book ?x - bin)
    (bin-in ?x - bin ?r - room)
    (lamp-on ?l - lamp)
    (lamp-in ?l - lamp ?r - room))
  (:functions (total-cost) - number)

  (:action walk
    :parameters (?from - room ?to - room ?d - door)
    :precondition (and (robot-in ?from) (door-between ?d ?from ?to) (door-open ?d))
    :effect (and (robot-in ?to) (not (robot-in ?from)) (increase (total-cost) 2)))

  (:action open-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-in ?r) (door-between ?d ?r ?other) (not (door-open ?d)))
    :effect (and (door-open ?d) (increase (total-cost) 1)))

  (:action close-door
    :parameters (?d - door ?r - room ?other - room)
    :precondition (and (robot-in ?r) (door-between ?d ?r ?other) (door-open ?d))
    :effect (and (not (door-open ?d)) (increase (total-cost) 1)))

  (:action take-book
    :parameters (?b - book ?r - room)
    :precondition (and (robot-in ?r) (book-in ?b ?r) (hands-free))
    :effect (and (carrying ?b) (not (book-in ?b ?r)) (not (hands-free)) (increase (total-cost) 1)))

  (:action take-from-shelf
    :parameters (?b - book ?s - shelf ?r - room)
    :precondition (and (robot-in ?r) (shelf-in ?s ?r) (shelved ?b ?s) (hands-free))
    :effect (and (carrying ?b) (not (shelved ?b ?s)) (not (hands-free)) (increase (total-cost) 1)))

  (:action shelve
    :parameters (?b - book ?s - shelf ?r - room)
    :precondition (and (robot-in ?r) (shelf-in ?s ?r) (carrying ?b))
    :effect (and (shelved ?b ?s) (hands-free) (not (carrying ?b)) (increase (total-cost) 1)))

  (:action lend
    :parameters (?b - book ?p - person ?r - room)
    :precondition (and (robot-in ?r) (person-in ?p ?r) (carrying ?b))
    :effect (and (lent-to ?b ?p) (hands-free) (not (carrying ?b)) (increase (total-cost) 1)))

  (:action drop-in-bin
    :parameters (?b - book ?x - bin ?r - room)
    :precondition (and (robot-in ?r) (bin-in ?x ?r) (carrying ?b))
    :effect (and (returned ?b ?x) (hands-free) (not (carrying ?b)) (increase (total-cost) 1)))

  (:action switch-on
    :parameters (?l - lamp ?r - room)
    :precondition (and (robot-in ?r) (lamp-in ?l ?r) (not (lamp-on ?l)))
    :effect (and (lamp-on ?l) (increase (total-cost) 1)))

  (:action switch-off
    :parameters (?l - lamp ?r - room)
    :precondition (and (robot-in ?r) (lamp-in ?l ?r) (lamp-on ?l))
    :effect (and (not (lamp-on ?l)) (increase (total-cost) 1)))
)
