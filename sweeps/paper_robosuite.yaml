# The paper's full RoboSuite protocol (seed §V, prior-work-notes §6.5): every agent, the five
# novelties, 10 seeds, 500k-step cap, evaluation every 20k steps on 20 episodes, faithful
# hyper-parameters (§10). About 150 runs × days of CPU each: for a cluster (--ray-address).
name: paper-robosuite
env: PickPlaceCan
agents: [hygoal, sac, sac_augmented, her, rapid]
novelties: [Hole, Elevated, Obstacle, Door, Lightoff]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
max_steps: 500000
eval_every: 20000
eval_episodes: 20
threshold: 0.8
