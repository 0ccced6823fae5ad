(define (problem library-evening) (:domain library)
  (:objects
    lobby reading-room stacks office - room
    stacks-door office-door archway - door
    atlas dictionary novel cookbook - book
    reference-shelf fiction-shelf - shelf
    librarian visitor - person
    desk-lamp reading-lamp - lamp
    returns-bin - bin)
  (:init
    (robot-in lobby) (hands-free)
    (door-between stacks-door reading-room stacks) (door-between stacks-door stacks reading-room)
    (door-between office-door lobby office) (door-between office-door office lobby)
    (door-between archway lobby reading-room) (door-between archway reading-room lobby)
    (door-open archway) (door-open office-door)
    (book-in atlas reading-room) (book-in dictionary lobby) (shelved novel fiction-shelf)
    (book-in cookbook office)
    (shelf-in reference-shelf stacks) (shelf-in fiction-shelf reading-room)
    (person-in librarian office) (person-in visitor reading-room)
    (lamp-in desk-lamp office) (lamp-in reading-lamp reading-room) (lamp-on desk-lamp)
    (bin-in returns-bin lobby)
    (= (total-cost) 0))
  (:goal (lamp-on reading-lamp))
  (:metric minimize (total-cost)))
