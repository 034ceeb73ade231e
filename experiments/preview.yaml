# A first look that fits minutes, not hours: 6 handcrafted scenes, msdm vs msm vs vpp,
# budget 10 (budget 5 read from its first 5 steps). Not the protocol; see small.yaml / fig3.yaml.
#
#   msdm evaluate --config experiments/preview.yaml --workers 2
#   msdm report experiments/results/preview.jsonl --out experiments/reports/preview
results: experiments/results/preview.jsonl
episode_config: diagrams/episode.yaml
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 1
seed: 0
scene_sets:
  - name: handcrafted
    folder: experiments/scenes/handcrafted
    limit: 6
agents:
  - name: msm
  - name: msdm
  - name: vpp
