# v_a of the authors' world (models/authors/push.pt): the recipe of the shipped v_a's chain
# in one stage from a seeded initialisation (planar-rollout prior, KL weight annealed to the
# 1/3 the shipped fine-tune ends at), on pushes in that world: dense and hard scenes of the
# 0.31 m compartment, the belief built from random views of 36 array views drawn per scene,
# seeds 5000000 + i (apart from every scene set and map dataset): 1099 pushes, about 100 min
# on 2 workers over two sessions (4-6 s a push when the machine is not shared), then 26
# epochs in the 45 min limit (card: 2817 s):
#   OMP_NUM_THREADS=1 msdm generate pushes --scenes 1099 --seed 5000000 --kinds dense,hard \
#       --scenario-name authors --views-per-scene 36 --workers 2 --out data/authors_pushes
#   OMP_NUM_THREADS=2 msdm train push --data data/authors_pushes \
#       --out models/authors/push.pt --config experiments/train/authors/push.yaml
data_dir: data/authors_pushes
out_file: models/authors/push.pt
completion_weights: models/authors/completion.pt
prior: planar
epochs: 80
max_minutes: 45
anneal_epochs: 6
max_kl_weight: 0.3333333
validate_every: 3
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
changed_weight: 5.0
progress: false
val_fraction: 0.2
