# v_o of the authors' world (models/authors/completion.pt), stage 1 of 2: the recipe of
# experiments/train/completion.yaml on maps of that world (0.31 m compartment, the camera
# arrays, 36 of their views per scene, dense and hard scenes from seeds no scene set uses; 36
# epochs: 47 min, most of it on one thread beside the hard sets' sampling):
#   msdm generate maps --scenes 400 --seed 8000000 --kinds dense,hard --out data/authors_maps \
#       --workers 2 --scenario-name authors --views-per-scene 36
#   OMP_NUM_THREADS=2 msdm train completion --data data/authors_maps \
#       --out runs/authors/stage1.pt --config experiments/train/authors/completion.yaml
# Then stage 2 (completion_long.yaml here) and the semantic scale fit.
data_dir: data/authors_maps
out_file: runs/authors/stage1.pt
epochs: 36
max_minutes: 60
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
