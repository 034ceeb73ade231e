# msm and msdm on the 26 handcrafted scenes, budget 10, with the candidate v_o trained on scenes
# after pushes as well (models/completion_pushed.pt; docs/research/pushes.md), about 2.5 min:
#   OMP_NUM_THREADS=1 msdm evaluate --config experiments/hc_v_o_pushed.yaml --workers 2
# Compare with the shipped v_o's episodes in experiments/results/fig3.jsonl (budget 10).
results: experiments/results/hc_v_o_pushed.jsonl
scenario_name: v_o_pushed
kinematic_views: true
budgets: [10]
repeats: 1
seed: 0
scene_sets:
- {name: handcrafted, folder: experiments/scenes/handcrafted}
agents:
- {name: msm}
- {name: msdm}
