# The paper's Table I (Sec. III-D): the information-gain + map-completion agent (msm) with
# the evidential completion model v_o vs its plain (cross-entropy) twin, budgets 5 and 10,
# on the Fig. 3 scenes.
#
#   msdm evaluate --config experiments/table1.yaml --workers 2
#   msdm report experiments/results/table1.jsonl --out experiments/reports/table1
#
# (msdm report takes several results files: `msdm report experiments/results/fig3.jsonl
# experiments/results/table1.jsonl --out DIR` puts Fig. 3 and Table I in one report.)
results: experiments/results/table1.jsonl
scenario_name: tall_compartment
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
scene_sets:
  - name: random
    random: {kind: random, first_seed: 1000000, count: 100}
  - name: handcrafted
    folder: experiments/scenes/handcrafted
agents:
  - name: msm                                  # evidential v_o (the scenario's weights)
    completion_weights: models/completion.pt
  - name: msm_plain                            # the non-evidential twin
    agent: msm
    completion_weights: models/completion_plain.pt
