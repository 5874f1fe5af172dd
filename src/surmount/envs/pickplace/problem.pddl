; The Pick&Place Can task (prior-work-notes §3.4): the can starts in bin 1 ("pick") and must end,
; released, in bin 2 ("drop"). The initial facts are the robot's prior knowledge of the scene; the
; agent adds what its detector reports at the start of each episode.
(define (problem pickplace-can)
  (:domain pickplace)
  (:init (at can pick) (at_gripper gripper pick) (open gripper))
  (:goal (and (at can drop) (not (picked_up can)))))
