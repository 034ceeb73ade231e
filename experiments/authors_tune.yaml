# The view-only agents on the hard tuning set of the authors' world (the `authors` scenario):
# random, rmc and msm on the 20 scenes of experiments/scenes/hard_tune, budget 10 (budget 5
# read off the same episodes), one seed. It checks, on scenes no result of the evaluation set
# is chosen on, that the budget binds there (msm gains from budget 5 to 10) and the agents'
# order, before the full protocol (experiments/authors.yaml) runs.
#
#   msdm evaluate --config experiments/authors_tune.yaml --workers 2 --resume
results: experiments/results/authors_tune.jsonl
scenario_name: authors
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 1
seed: 0
scene_sets:
  - name: hard_tune
    folder: experiments/scenes/hard_tune
agents:
  - name: random
  - name: rmc
  - name: msm
