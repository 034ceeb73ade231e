# A batch that fits a 2-core machine: 20 random + 26 handcrafted scenes, every agent of
# Fig. 3 plus msm with the plain completion model (Table I) in one results file, budget 10
# run and budget 5 read from its first 5 steps. Stochastic agents (random, rmc) get 2
# repeats here (the paper: 4; experiments/fig3.yaml). 46 x (2 + 2 + 1 + 1 + 1 + 1) = 368
# episodes.
#
#   msdm evaluate --config experiments/small.yaml --workers 2     # add --resume to continue
#   msdm report experiments/results/small.jsonl --out experiments/reports/small
results: experiments/results/small.jsonl
scenario_name: tall_compartment
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 2
seed: 0
scene_sets:
  - name: random
    random: {kind: random, first_seed: 1000000, count: 20}
  - name: handcrafted
    folder: experiments/scenes/handcrafted
agents:
  - name: random
  - name: rmc
  - name: msm
  - name: msdm
  - name: vpp
  - name: msm_plain
    agent: msm
    completion_weights: models/completion_plain.pt
