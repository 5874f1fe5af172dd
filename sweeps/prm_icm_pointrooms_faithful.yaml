# sweeps/prm_icm_pointrooms.yaml with the original operator learner (§6.3): a fluent's jump of more
# than one cell is dropped instead of learned as an assignment. Only the agents with a machine.
#   surmount --plugin tests/families/pointrooms_plugin.py sweep sweeps/prm_icm_pointrooms_faithful.yaml --out results/prm_icm_pointrooms_faithful
name: prm-icm-pointrooms-faithful
env: PointRooms
agents: [prm_icm, prm]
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
  imagination_assign_jumps: false
