# Issue 39's paired comparison on the hard evaluation set: msdm with the authors' push method
# (the package's `default` scenario) against msm (the same views, stop rule and models, no
# pushes) and vpp, on the 26 hard evaluation scenes (each hiding 4-9 objects from every
# array view), budget 10 with budget 5 read off the same episodes. msdm and vpp sample their
# pushes at random: seeds 0-4; msm is deterministic (its records are identical at seeds 0-4:
# experiments/results/seeds_default_hc.jsonl), so it runs seed 0 and `msdm report` pairs
# each scene's msdm mean with it. The random scenes are experiments/pushes_dense.yaml.
#
#   msdm evaluate --config experiments/pushes.yaml --workers 2 --resume
#   msdm report experiments/results/pushes.jsonl experiments/results/pushes_dense.jsonl \
#       --out experiments/reports/pushes
results: experiments/results/pushes.jsonl
scenario_name: default
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 1
seed: 0
scene_sets:
  - name: hard
    folder: experiments/scenes/hard_eval
agents:
  - name: msm
  - {name: msdm, repeats: 5}
  - {name: vpp, repeats: 5}
