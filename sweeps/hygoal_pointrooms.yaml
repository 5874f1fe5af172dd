# Issue 14 on the fast test family: HyGOAL with relabelled transitions terminal where their goal
# is reached (hygoal), with SB3's stored done flags (hygoal_stored, the original), and flat SAC.
# Gate needs an intermediate symbolic state (the button); Mirror does not. Every agent acts on the
# free action components only, so that the comparison isolates the done flags.
#   surmount --plugin tests/families/pointrooms_plugin.py sweep sweeps/hygoal_pointrooms.yaml --out results/hygoal_pointrooms
name: hygoal-pointrooms
env: PointRooms
agents: [hygoal, hygoal_stored, sac]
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
