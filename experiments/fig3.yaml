# The paper's Fig. 3 protocol (Sec. III-C): 100 random + 26 handcrafted scenes, the five
# agents, budgets 5 and 10, 4 repeats for the stochastic agents (random, rmc).
#
#   msdm evaluate --config experiments/fig3.yaml --workers 2      # resumable: add --resume
#   msdm report experiments/results/fig3.jsonl --out experiments/reports/fig3
#
# Budget 5 is read from the first 5 steps of each budget-10 episode (derive_budgets; an
# episode that pushed within steps 3-5, where budget 5 leaves too few views after a push,
# is run at budget 5 as well, see msdm_drake/eval/batch_config.py). That is 126 scenes x (4 + 4 + 1 + 1 + 1) seeds = 1386
# episodes, 2772 records.
results: experiments/results/fig3.jsonl
scenario_name: tall_compartment
kinematic_views: true          # batch setting: fast view-to-view moves (pushes simulated)
budgets: [5, 10]
derive_budgets: true
repeats: 4
seed: 0
scene_sets:
  - name: random
    random: {kind: random, first_seed: 1000000, count: 100}   # held out: training 0-399
  - name: handcrafted
    folder: experiments/scenes/handcrafted
agents:
  - name: random
  - name: rmc
  - name: msm
  - name: msdm
  - name: vpp
