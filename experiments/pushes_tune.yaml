# Issue 39's push settings on the hard tuning set of the authors' world (20 scenes that the
# evaluation never uses), budget 10 (budget 5 read off the same episodes), seed 0: msm, msdm
# as it is, and msdm with one push setting changed at a time (blend, step3, front_faces, the
# push score's screen) or all of the authors' at once with K = 80 and the screen, and then
# that with one setting changed back (experiments/pushes_tune.scenarios.yaml). Every agent
# runs on the same scenes and seed, so `msdm report` pairs them per scene.
#
#   msdm evaluate --config experiments/pushes_tune.yaml --workers 2 --resume
results: experiments/results/pushes_tune.jsonl
scenario_file: experiments/pushes_tune.scenarios.yaml
scenario_name: authors
kinematic_views: true
budgets: [5, 10]
derive_budgets: true
repeats: 1
seed: 0
scene_sets:
  - name: hard_tune
    folder: experiments/scenes/hard_tune
agents:
  - name: msm
  - name: msdm
  - {name: msdm_blend, agent: msdm, scenario_name: blend}
  - {name: msdm_step3, agent: msdm, scenario_name: step3}
  - {name: msdm_front_faces, agent: msdm, scenario_name: front_faces}
  - {name: msdm_screen, agent: msdm, scenario_name: screen}
  - {name: msdm_authors, agent: msdm, scenario_name: authors_pushes}
  - {name: msdm_authors_forget, agent: msdm, scenario_name: authors_forget}
  - {name: msdm_authors_gamma2, agent: msdm, scenario_name: authors_gamma2}
  - {name: msdm_authors_moved1, agent: msdm, scenario_name: authors_moved1}
