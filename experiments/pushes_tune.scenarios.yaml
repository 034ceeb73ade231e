# The push settings tried on the hard tuning set (issue 39; experiments/pushes_tune.yaml).
# `authors` restates the package's `authors` scenario (the authors' world with the first push
# method; a file's YAML anchors cannot reach another file), and each variant changes one push
# setting of it, so that every agent of the batch differs from msdm in what its name says.
# `authors_moved1` is the package's `default` now (docs/research/authors_pushes.md).
authors: &authors
  completion_weights: models/authors/completion.pt
  push_weights: models/authors/push.pt
  station:
    clear_height: 0.31
    camera:
      focal: !FovDegrees {y: 58}
    views:
      layout: arrays
  policy: &policy
    push_rules: &rules {}

# The map after a push: v_a's prediction blended with the belief by its change head.
blend:
  <<: *authors
  policy:
    <<: *policy
    push_reset: {rule: blend}

# Pushes from step 3 on, a view after each (the authors' rule).
step3:
  <<: *authors
  policy:
    <<: *policy
    push_rules: {first_push_step: 3, views_before_push: 1}

# The authors' start points: just before the front faces the opening sees, aimed at an
# occupied column within 6 cm.
front_faces:
  <<: *authors
  policy:
    <<: *policy
    push_sampler: {start_points: front_faces, target_radius: 0.06}

# The push score pruned: every view ranked with 24 px rays on each predicted belief, the
# best 32 evaluated with the 8 px ones (experiments/push_score_screen.py).
screen:
  <<: *authors
  policy:
    <<: *policy
    push_ig: {screen_stride: 24, views: 32}

# All of the authors' push method at once, with their 80 candidates a decision and every
# candidate kept.
authors_pushes: &authors_pushes
  <<: *authors
  policy: &authors_policy
    <<: *policy
    k_pushes: 80
    push_ig: {screen_stride: 24, views: 32}
    push_reset: {rule: blend}
    push_rules: {first_push_step: 3, views_before_push: 1, max_moved_objects: 0}
    push_sampler: {start_points: front_faces, target_radius: 0.06}

# The authors' push method with one setting changed back (the second round, once
# `authors_pushes` was the only variant that pushed): the map forgotten after a push, a
# stronger preference for views (γ = 2), the moved-object filter on (at most 1 object moved).
authors_forget:
  <<: *authors_pushes
  policy:
    <<: *authors_policy
    push_reset: {rule: forget}

authors_gamma2:
  <<: *authors_pushes
  policy:
    <<: *authors_policy
    gamma: 2.0

authors_moved1:
  <<: *authors_pushes
  policy:
    <<: *authors_policy
    push_rules: {first_push_step: 3, views_before_push: 1, max_moved_objects: 1}
