# v_o (models/completion.pt), stage 2 of 2: the weights of experiments/train/completion.yaml,
# then sequences of 5-10 views only (with l uniform in [1, 10], step t is trained in only
# (11 - t) / 10 of the sequences), at a third of the learning rate, KL unannealed, on maps
# that add the handcrafted templates (an occluder row hiding an object) to the random and
# structured scenes, from seeds no other set uses:
#   msdm generate maps --scenes 540 --seed 3000000 --kinds random,structured,handcrafted \
#       --out data/maps_mixed --workers 2
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps_mixed --out runs/vo13/stage2.pt \
#       --config experiments/train/completion_long.yaml
# (8 epochs, 19.0 min; 58.2 min with stage 1, the card's total_time_s), then the semantic
# evidence scale fitted on the validation scenes (1.5), writing the shipped file:
#   python experiments/fit_evidence_scales.py --weights runs/vo13/stage2.pt \
#       --out models/completion.pt --occupancy-scales 1 --semantic-scales 1,1.25,1.5,2,2.5,3
init_weights: runs/vo12/stage1.pt
data_dir: data/maps_mixed
out_file: runs/vo13/stage2.pt
epochs: 20
max_minutes: 18
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
min_views: 5
max_views: 10
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
