# The cautious scenario of diagrams/episode_cautious_pushes.yaml (one push per episode, after
# two views, the neighbours of a moved object counted as moved, γ 0.9, a last push instead of
# the completion stop) with K = 20 push candidates instead of 10; the seeds batch
# experiments/seeds/cautious_k20_hc.yaml runs it (experiments/pushes.md, "Seeds").
voxel_size: 0.01                        # m (1 cm: 80 x 40 x 40 voxels)
budget: 10                              # actions per episode (`--budget` overrides)
completion_weights: models/completion.pt  # v_o (rmc, msm, msdm, vpp)
push_weights: models/push.pt            # v_a (msdm, vpp)
meshcat: false                          # `--meshcat` turns it on
realtime_rate: 1.0                      # with Meshcat; 0 = as fast as possible
print_status: false
max_sim_time: 600.0                     # s; an episode still running is stopped with an error
max_wall_time: 3600.0                   # s; likewise
planner:
  period: 0.05                          # s between planner updates
  kinematic_views: false                # batch setting: fast view moves (`--kinematic-views`)
  kinematic_view_duration: 0.2          # s, shortest view move with kinematic_views (full joint speed)
  motion:
    speed_factor: 0.5                   # share of the joint velocity limits
    acceleration_limit: 8.0             # rad/s², every joint (trapezoidal velocity profile)
    min_clearance: 0.005                # m, robot vs shelf and robot vs itself
policy:
  gamma: 0.9                            # Eq. (4) (the paper: 1.1)
  k_pushes: 20                          # K push candidates per decision (the cautious scenario: 10)
  lazy_planning: true                   # plan pushes best first, only while one could win
  stop_completion: 0.95                 # stop once 95 % of the voxels are confident (p <= 0.1 or >= 0.9)
  views_after_push: 3                   # push only while 3 more steps of the budget remain
  max_moved_objects: 1                  # drop pushes whose planar rollout moves more objects (0: the paper, all)
  moved_object_margin: 0.01             # m; objects this near a moved one count as moved too
  views_before_push: 2                  # views since the start or the last push before a push (0: the paper)
  max_pushes: 1                         # pushes per episode (0: no limit, the paper)
  push_before_stop: true                # msdm: push once instead of a completion stop, if it has not pushed
  last_push_rank: 0                     # that last push: the best (0) or the k-th best candidate (analysis)
  push_reset:                           # what the map forgets after an executed push
    region: map                         # map: all of it; corridor: the columns along the push
    keep: 0.0                           # share of the evidence kept there (1: v_a's prediction as is)
sleep:                                  # resting objects asleep until the arm or a moving object comes near
  enabled: true
  wake_distance: 0.02                   # m
