# The named episode scenarios of `msdm run|demo|diagram|evaluate|bench` (each an
# msdm_drake.systems.episode_diagram.EpisodeConfig). Pick one with `--scenario-name NAME`
# (default: `default`); pass a file of your own with `--scenario-file FILE`. A variant merges
# another (YAML `<<:`) and changes only what differs; a key left out keeps its default (the
# merge is shallow: a variant that gives `station:` gives all of it, and what it leaves out
# takes EpisodeConfig's code defaults, which are the tall compartment's).
# `default` is the authors' benchmark world (docs/authors_world.md); `tall_compartment` is
# the world of the first committed results, and the research variants below build on it.
# The budget, fast view moves (`--kinematic-views`), Meshcat (`--meshcat`) and status
# printing are options of the command that runs the episode, not scenario settings.

# The authors' benchmark world (shelf_gym): a compartment 0.31 m tall (the lowest every
# catalog object stands upright in with 1 cm to spare; theirs is ~0.265 m), their camera
# (640 x 480, 58° vertical field of view), their three curved camera arrays (234 of the 300
# views reachable), their semantic-column stop rule, and models trained in this world
# (`msdm generate maps|pushes`, then `msdm train`; experiments/train/authors/).
default: &default
  voxel_size: 0.01                        # m (1 cm: 80 x 40 x 31 voxels)
  completion_weights: models/authors/completion.pt  # v_o (rmc, msm, msdm, vpp)
  push_weights: models/authors/push.pt    # v_a (msdm, vpp)
  station:
    clear_height: 0.31                    # m, board top to the top board's underside
    camera:
      focal: !FovDegrees {y: 58}          # their 58° vertical field of view (≈ 73° across)
    views:
      layout: arrays                      # three curved 10 x 10 arrays aimed at x = -0.3, 0, 0.3 m
  simulator:                              # Drake's SimulatorConfig
    target_realtime_rate: 1.0             # with Meshcat (without, as fast as possible)
  max_sim_time: 600.0                     # s; an episode still running is stopped with an error
  max_wall_time: 3600.0                   # s; likewise
  planner:
    period: 0.05                          # s between planner updates
    kinematic_view_duration: 0.2          # s, shortest view move with --kinematic-views
    motion:
      speed_factor: 0.5                   # share of the joint velocity limits
      acceleration_limit: 8.0             # rad/s², every joint (trapezoidal velocity profile)
      min_clearance: 0.005                # m, robot vs shelf and robot vs itself
  policy: &default_policy               # the authors' push method, our moved-object filter (docs/research/authors_pushes.md)
    gamma: 1.1                            # Eq. (4): a view pair's IG is weighed by gamma against a push's
    k_pushes: 80                          # K push candidates per decision (the authors' 80)
    lazy_planning: true                   # plan pushes best first, only while one could win
    stop:                                 # map completion (paper Sec. II-G): stop once it reaches the threshold
      measure: columns                    # semantic columns mapped (the authors'); voxels: confident 3D voxels
      threshold: 0.95                     # share (paper: 95 %)
      column_confidence: 0.85             # a column is mapped once its top class probability exceeds this
      median_filter: 5                    # columns; over the top class probabilities first
    push_sampler:                         # where push candidates start and what they aim at
      start_points: front_faces           # before the front faces the opening sees (the authors'); frontier: at frontiers
      target_radius: 0.06                 # m; aimed at a likely occupied column this near
    push_ig:                              # the push score max_v IG(v | predicted belief), pruned
      screen_stride: 24                   # px; every view ranked with rays this coarse (0: no screen)
      views: 32                           # then the best 32 scored with the policy's rays
    push_rules: &default_push_rules       # when msdm and vpp may push at all
      views_before_push: 1                # views since the start or the last push before a push (0: the paper)
      first_push_step: 3                  # steps taken before the first push (the authors' code: 3)
      views_after_push: 3                 # push only while 3 more steps of the budget remain
      max_pushes: 0                       # pushes per episode (0: no limit, the paper)
      max_moved_objects: 1                # drop pushes whose planar rollout moves more objects (0: keep all, the paper)
      moved_object_margin: 0.0            # m; objects this near a moved one count as moved too
      push_before_stop: false             # msdm: push once instead of a completion stop, if it has not pushed
    push_reset:                           # the map after an executed push
      rule: blend                         # the map and v_a's prediction mixed by its change head (the authors'); forget: the region below forgotten
      region: map                         # map: all of it; corridor: the columns along the push
      keep: 0.0                           # forget: share of the evidence kept there
  sleep:                                  # resting objects asleep until the arm or a moving object comes near
    enabled: true
    wake_distance: 0.02                   # m

# `default` under the name the results of that world were made with.
# The authors' world with the push method its first results were made with
# (experiments/results/authors.jsonl): 10 candidates from frontiers, every view scored for
# each, pushes from the first step, at most one object moved, the map forgotten after a push.
authors:
  <<: *default
  policy: &first_push_policy
    <<: *default_policy
    k_pushes: 10
    push_sampler: {}                      # the code defaults: frontier starts, targets within 0.15 m
    push_ig: {screen_stride: 0}           # no screen: every view scored on every predicted belief
    push_rules: &first_push_rules
      <<: *default_push_rules
      views_before_push: 0
      first_push_step: 0
      max_moved_objects: 1
    push_reset: {rule: forget, region: map, keep: 0.0}

# The benchmark world the first committed results were made in (experiments/): the 0.40 m
# compartment, the camera's 58° across, its 36 views on a grid, the models trained there,
# stopping on the share of confident 3D voxels.
tall_compartment: &tall_compartment
  <<: *default
  completion_weights: models/completion.pt
  push_weights: models/push.pt
  station:                                # the camera left out: the code default, 58° across
    clear_height: 0.40
    views:
      layout: grid
  policy: &tall_policy
    <<: *first_push_policy
    stop:
      measure: voxels

# Cautious pushes (docs/research/pushes.md, "Cautious pushes"): one push per episode, after
# two views, the neighbours of a moved object counted as moved, gamma 0.9, and msdm pushing
# once instead of stopping on completion when it has not pushed.
cautious_pushes:
  <<: *tall_compartment
  policy: &cautious_policy
    <<: *tall_policy
    gamma: 0.9
    push_rules: &cautious_push_rules
      <<: *first_push_rules
      views_before_push: 2
      max_pushes: 1
      moved_object_margin: 0.01
      push_before_stop: true

# Every sampled push candidate kept, as in the paper (the default drops the pushes whose
# planar rollout moves more than one object).
paper_pushes:
  <<: *tall_compartment
  policy:
    <<: *tall_policy
    push_rules:
      <<: *first_push_rules
      max_moved_objects: 0

# The candidate v_o trained on scenes after pushes as well (models/completion_pushed.pt), with
# every push candidate kept, as when its results were made.
v_o_pushed:
  <<: *tall_compartment
  completion_weights: models/completion_pushed.pt
  policy:
    <<: *tall_policy
    push_rules:
      <<: *first_push_rules
      max_moved_objects: 0

# The cautious pushes with K = 20 candidates a decision (the seeds study,
# docs/research/pushes.md, "Seeds").
cautious_pushes_k20:
  <<: *tall_compartment
  policy:
    <<: *cautious_policy
    k_pushes: 20
