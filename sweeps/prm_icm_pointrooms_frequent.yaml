# Issue 10, item 1: the ICM trained often (one 128-sample update every 8 steps, one persistent
# optimiser) against the faithful schedule of sweeps/prm_icm_pointrooms.yaml (one 1000-sample update
# every 1000 steps with a fresh optimiser); everything else is that sweep's.
#   surmount --plugin tests/families/pointrooms_plugin.py sweep sweeps/prm_icm_pointrooms_frequent.yaml --out results/prm_icm_pointrooms_frequent
name: prm-icm-pointrooms-frequent
env: PointRooms
agents: [prm_icm, icm]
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
  icm_schedule: frequent
