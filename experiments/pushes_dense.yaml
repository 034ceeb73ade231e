# Issue 39's paired comparison on the 100 dense random scenes of the authors' protocol (where
# pushing should do no harm): msdm with the authors' push method, msm and vpp, one seed,
# budget 10 with budget 5 read off the same episodes. The hard set is
# experiments/pushes.yaml (its header has the report command).
#
#   msdm evaluate --config experiments/pushes_dense.yaml --workers 2 --resume
results: experiments/results/pushes_dense.jsonl
scenario_name: default
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 1
seed: 0
scene_sets:
  - name: dense
    random: {kind: dense, first_seed: 1000000, count: 100}
agents:
  - name: msm
  - name: msdm
  - name: vpp
