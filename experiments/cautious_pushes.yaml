# msdm and vpp on the Fig. 3 scenes (100 random + 26 handcrafted), budget 10, with cautious
# pushes (the cautious_pushes scenario; docs/research/pushes.md, "A last push before
# stopping"), about 8 min; compare with msm's episodes in experiments/results/fig3.jsonl:
#   OMP_NUM_THREADS=1 msdm evaluate --config experiments/cautious_pushes.yaml --workers 2
results: experiments/results/cautious_pushes.jsonl
scenario_name: cautious_pushes
kinematic_views: true
budgets: [10]
repeats: 1
seed: 0
scene_sets:
  - name: random
    random: {kind: random, first_seed: 1000000, count: 100}
  - name: handcrafted
    folder: experiments/scenes/handcrafted
agents:
  - name: msdm
  - name: vpp
