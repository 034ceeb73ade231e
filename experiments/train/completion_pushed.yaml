# v_o on scenes after pushes as well (issue #5's experiment, not the shipped v_o): the shipped
# v_o fine-tuned on maps whose scenes are half settled (random, structured, handcrafted) and
# half as one simulated push left them (`pushed`, msdm_drake/data/pushed_scenes.py), from seeds
# no other set uses, with stage 2's sequences of 5-10 views at half its learning rate:
#   msdm generate maps --scenes 480 --seed 9000000 \
#       --kinds random,pushed,structured,pushed,handcrafted,pushed --out data/maps_pushed --workers 2
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps_pushed --out runs/vo_pushed/ft.pt \
#       --config experiments/train/completion_pushed.yaml
# then the semantic evidence scale fitted on its validation scenes:
#   python experiments/fit_evidence_scales.py --weights runs/vo_pushed/ft.pt \
#       --out runs/vo_pushed/completion.pt --occupancy-scales 1 --semantic-scales 1,1.25,1.5,2
init_weights: models/completion.pt
data_dir: data/maps_pushed
out_file: runs/vo_pushed/ft.pt
epochs: 20
max_minutes: 14
base_channels: 16
levels: 3
batch_size: 8
lr: 0.0005
anneal_epochs: 0
min_views: 5
max_views: 10
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
