# PRM&ICM (issue 10) on the fast test family, next to the flat agent it is built on: prm_icm,
# its ablations icm and prm, sac_augmented (the same observation, reward and SAC) and prm_her
# (the machine with HER on symbolic goals, the original's --prm_her). Gate needs
# an intermediate state (the button unlocks the doorway), Mirror a new control. The settings are
# those of sweeps/hygoal_pointrooms.yaml; the ICM and the machine keep their faithful defaults.
#   surmount --plugin tests/families/pointrooms_plugin.py sweep sweeps/prm_icm_pointrooms.yaml --out results/prm_icm_pointrooms
name: prm-icm-pointrooms
env: PointRooms
agents: [prm_icm, icm, prm, sac_augmented, prm_her]
novelties: [Gate, Mirror]
seeds: [0, 1, 2]
max_steps: 6000
eval_every: 500
eval_episodes: 10
threshold: 0.9
agent_params:
  free_actions: true
  net_arch: [64, 64]
  learning_starts: 100
  buffer_size: 20000
  batch_size: 64
  max_episode_steps: 15
