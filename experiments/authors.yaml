# The Fig. 3 protocol in the authors' benchmark world (the `authors` scenario: a 0.31 m
# compartment, their camera arrays, their stop rule): 100 dense scenes (their density rule)
# and the 26 hard evaluation scenes (each hiding 4-9 objects from every array view), the
# five agents, budgets 5 and 10; and Table I there: msm with the plain twin of v_o
# (msm_plain) on the same scenes. It runs once that world's models are trained
# (experiments/train/authors/); until then the batch stops before its first episode, naming
# the missing weights file and the command that makes it.
#
#   msdm evaluate --config experiments/authors.yaml --workers 2 --resume
results: experiments/results/authors.jsonl
scenario_name: authors
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 4
seed: 0
scene_sets:
  - name: dense
    random: {kind: dense, first_seed: 1000000, count: 100}
  - name: hard
    folder: experiments/scenes/hard_eval
agents:
  - name: random
  - name: rmc
  - name: msm
  - name: msdm
  - name: vpp
  - name: msm_plain                            # Table I: the non-evidential twin of v_o
    agent: msm
    completion_weights: models/authors/completion_plain.pt
