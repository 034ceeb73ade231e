# msdm with the cautious scenario on the 26 handcrafted scenes at seeds 0-4 (budget 10), against msm
# (docs/research/pushes.md, "Seeds"); about 5 min:
#   OMP_NUM_THREADS=1 msdm evaluate --config experiments/seeds/cautious_hc.yaml --workers 2
results: experiments/results/seeds_cautious_hc.jsonl
scenario_name: cautious_pushes
kinematic_views: true
budgets: [10]
repeats: 5
seed: 0
scene_sets:
  - name: handcrafted
    folder: experiments/scenes/handcrafted
agents:
  - name: msdm
    repeats: 5
  - name: msm
    repeats: 5
