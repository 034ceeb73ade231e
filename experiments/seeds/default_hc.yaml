# msdm and vpp with the default scenario on the 26 handcrafted scenes at seeds 0-4 (budget
# 10), against msm (docs/research/pushes.md, "Seeds"); about 6 min:
#   OMP_NUM_THREADS=1 msdm evaluate --config experiments/seeds/default_hc.yaml --workers 2
results: experiments/results/seeds_default_hc.jsonl
scenario_name: tall_compartment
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
  - name: vpp
    repeats: 5
