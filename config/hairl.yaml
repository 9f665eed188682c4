# Learning from demonstrations (trainer_node, launch/train.launch,
# hairl_train): H-AIRL and the paper's comparison set. Defaults follow the
# H-AIRL reference implementation (LucasCJYSDL/HierAIRL) where it is sound;
# each deviation says why.
task: hopper              # hopper | walker2d | antpush | ant | antgoal | patrol | hopper_heavy_torso (hopper, torso twice as heavy) | antgoal_disabled (antgoal, back legs disabled)
# hairl        AIRL on (S, Z, Z', A) + directed information, SA policy
# option_airl  AIRL on (S, Z, Z', A), no directed information
# hgail        GAIL on (S, Z, Z', A) + directed information
# option_gail  GAIL on (S, Z, Z', A), no directed information
# gail, airl   flat policy, discriminator on (S, A)
# bc, hbc      behaviour cloning, flat / hierarchical (EM with the E-step)
# ppo, option_ppo  PPO, flat / hierarchical, on `reward` (no demos)
# The algo decides policy.kind (option or flat).
algo: hairl
seed: 0                   # fixes the whole run (envs, networks, demo choice)
iterations: 2000          # reference: 2000 (about 8.2 M env steps)
demo_steps: 1000          # whole demo episodes, shuffled by seed, up to this many steps (0: all); paper: Hopper 1000, Walker 5000
# A learned reward, a run's reward.pt (every adversarial run writes one
# beside policy.pt), for algo ppo or option_ppo to train a fresh policy on:
# no demos, no discriminator. A reward over N options needs option_ppo with
# policy.options N; one of another task or sizes is refused. These algos use
# the task, seed, iterations, policy, ppo, evaluation and threads settings
# only (the imitation settings below do not apply; config/reward_ppo.yaml
# sets PPO from scratch).
reward: ""
# With a shaped reward (learned with discriminator.shaped, as
# config/hairl_shaped.yaml does): pay its whole f = g + gamma h(S') - h(S),
# the potential h saved with g included, instead of g alone. h holds what
# the source's dynamics made of the expert's value; false: g, AIRL's
# disentangled reward.
reward_potential: false
# E-step for unannotated demos (annotated ones skip it): viterbi, the MAP
# option path under the current policy (the reference's default), or
# posterior, samples from the GRU posterior (the paper's Algorithm 1).
e_step: viterbi
# Demos annotated with options (the AntPush expert's stages, patrol's):
# use, train on their labels and skip the E-step; check, run the E-step as
# on unannotated demos (the paper's setting) and log its agreement with
# them (metrics column option_agreement, best many-to-one mapping).
demo_labels: use
il_weight: 1.0            # alpha_2, the imitation reward's weight
di_weight: 1.0e-4         # alpha_1, the posterior log-likelihood bonus (reference 1e-4)
di_entropy: 1.0e-4        # high-level entropy bonus with directed information (reference 1e-4)
# AIRL reward: d = D itself, in (0, 1) (what the reference's Hopper and
# Walker code uses); logit = log D - log(1 - D) = f - log pi (the paper's
# form, computed in log space); softplus = -log(1 - D) = softplus(f - log pi)
# (the reference's AntPush form), positive like d but unbounded above. On
# tasks that end when the robot falls, logit is mostly negative and the policy
# learns to fall at once (measured on Hopper: training episodes shrank from 16
# to 6 steps in 30 iterations); d's and softplus's positive reward keeps it
# alive. Use logit on tasks without termination. f = f alone, AIRL's
# disentangled reward (D's logit without the policy's -tau log pi); signed
# like logit, so with absorbing states on tasks that terminate.
airl_reward: d
# tau in D = exp f / (exp f + pi^tau), so AIRL's reward is f - tau log pi:
# the weight of the policy's own entropy (the paper and reference: 1).
# At 1, once the std bound falls D tells the samples apart by log pi alone,
# the accuracy gate closes and the policy optimises a frozen f. At 0.1 the
# discriminator keeps training; measured on Hopper (bench/results/README.md), seeds 0/1/2
# ended at 3,331 / 3,390 / 3,305 (tau 1: 3,284 / 1,979 / 2,815).
airl_temperature: 0.1
# tau_H, the same weight for the high level's log pi: D = exp f / (exp f +
# pi_H^tau_H pi_L^tau). 1: the paper; the reward then pays for uncertain
# option choices too. 0 measured worse (Hopper seed 1: confident options,
# training returns fell to ~1,700 by iteration 1,000; Walker2d seed 0 stood
# still), so the option entropy it pays for helps training.
airl_option_temperature: 1.0
# The low level's log pi in AIRL's D = exp f / (exp f + pi) and its reward.
# sampled: the Gaussian density of the sampled action, and of the clipped
# action for the demos (the reference, which ignores the clipping). executed:
# the likelihood of the action the robot executed, for both: inside the
# control range the density, at a bound the mass of the tail beyond it (every
# action past the bound executes as the bound). Hopper's expert saturates
# 30-59 % of two actuators' steps, and under "sampled" a policy whose mean
# sits anywhere past a bound (executing the same action) has a low density at
# the expert's clipped action, which lets D tell the expert by log pi alone.
# Measured mixed on Hopper (bench/results/README.md): seed 1 ended at 3,164 (sampled: 1,979),
# seeds 0 and 2 did worse than sampled by iterations 1,000 and 750; Walker2d
# seed 1 still stood.
airl_log_pi: sampled
# Environments (of ppo.envs) whose rollouts take the argmax option, with
# sampled actions; the high level learns from the others only. The paper's
# evaluation takes the argmax option, and an SA high level whose switches
# each have a probability below one half never switches under it: it locks
# into one option, which the low level never trained to hold (Hopper seed 1:
# sampled 3,314, argmax 2,243; bench/results/README.md). These environments train the low
# level on the option sequences the argmax makes. 0: none (the paper).
# Measured at 2 on Hopper: seed 2 ended at 3,354 (default 2,815), seeds 0 and
# 1 decayed earlier than the default (bench/results/README.md).
argmax_option_envs: 0
# Learn the reward of the absorbing state that follows a termination (Kostrikov
# et al., Discriminator-Actor-Critic, 2019): the discriminator scores it like
# any state (experts that never fall teach it that falling is the policy's
# doing), and a terminal step's value becomes that reward / (1 - gamma).
# false: a terminal step is worth 0 (the reference). With logit it stops the
# fall-at-once failure (measured on Hopper, seed 1, 1,000 demo steps: training
# returns 2,000-3,000), but the deterministic policy still fell often
# (evaluations 212-2,860 over iterations 200-335); with d or softplus it pays
# for falling until the absorbing value has been learned.
absorbing: false
# How far the low level's log-std upper bound falls, linearly, over the run
# from policy.log_std_max (0: fixed, as the reference). AIRL's reward
# f - log pi pays for entropy, so the std sits at its bound all run (measured
# on Hopper) and the bound is in effect the exploration schedule: from -1 to
# -2 here (sigma 0.37 -> 0.14), since the expert's demos are its mean actions.
log_std_max_drop: 1.0
discriminator_every: 3    # iterations between discriminator updates (reference 3)
discriminator_epochs: 10  # reference 10
# An update stops before an epoch once the discriminator tells this share of
# its samples apart (mean of expert and policy accuracy); 1: never (the
# reference). Measured on Hopper (seed 0, 1,000 demo steps, with the two
# schedules above and below): 1 -> the discriminator wins (accuracy
# 0.95 / 0.98) and the policy decays from 3,300 to 2,400 after iteration
# 1,100; 0.8 -> final 3,284 (91.5 % of the demos). With 0.8 it trained only
# in the first ~200 iterations: the policy's log pi, rising as the std bound
# falls, then keeps its accuracy above 0.8, and the policy learns against
# that reward.
discriminator_max_accuracy: 0.8
# What that gate measures: d, D's accuracy (mean of expert and policy);
# d_and_f, the lower of D's and of f's own accuracy at its best threshold.
# AIRL's D = exp f / (exp f + pi) tells the samples apart by log pi alone once
# the policy's std is small or its actions drift, so the d gate closes with f
# learning nothing; d_and_f keeps f learning until f itself separates them.
# Measured (bench/results/README.md): with d_and_f the discriminator trained every update and
# won instead (accuracy 0.98 / 0.99, mean d 0.02): Hopper seed 1 ended at
# 2,626 (d: 1,979) with lower training returns, Walker2d seed 1 still stood.
# (f alone would not do as a gate: on Hopper f separated 92 % at iteration 37
# while D, offset by log pi, called 83 % of the policy's samples expert.)
discriminator_gate: d
# Epochs every discriminator update runs before the gate above may stop it
# (0: the gate can skip whole updates). The gate closes for good when the
# policy's log pi alone tells the samples apart (its std shrinking, or its
# actions drifting from the expert's): then f is frozen, and a policy that
# found a poor optimum of the frozen reward (standing, on Walker2d seed 1)
# stays there.
discriminator_min_epochs: 0
# Policy samples of earlier updates kept for the discriminator: each update
# draws as many as its rollout has steps from a uniform sample (this many)
# of every step so far, and its epochs take their policy samples from the
# two together (AIRL's "fusion" of past policies; an epoch takes as many
# steps as without). The learned reward then keeps scoring low what
# earlier policies did (a hopper that stands) after the policy has left it.
# 0: none (the paper). The replay is part of state.pt (~130 bytes a sample
# on Hopper).
discriminator_replay: 0
discriminator_minibatch: 256
discriminator_lr: 1.0e-3  # Adam, reference 1e-3
discriminator_weight_decay: 3.0e-5  # reference 3e-5
gradient_penalty: 10.0    # zero-centred, on the expert samples' input gradient: S, A, and S' when shaped (reference 10)
posterior_epochs: 1       # passes over each rollout's episodes (the GRU is serial in time: each costs ~0.2 s)
posterior_lr: 1.0e-3
bc_epochs: 10             # behaviour cloning: passes over the demos per iteration
bc_minibatch: 256
bc_lr: 1.0e-3
# The warm start fits the low level's std too (true, plain behaviour
# cloning) or its means only (false: the std stays where it starts). Fitted,
# the std shrinks to the demos' small residual and AIRL's -log pi reward
# drives it back to its bound within ~30 iterations, with PPO KL spikes of
# 0.2-1.2 that break the cloned gait. false measured mixed (bench/results/README.md): Walker2d
# seed 1 walked instead of standing (3,292 against 979 at iteration 210), but
# Hopper seed 0 fell into a trap of its own (training returns ~1,500 from
# iteration 600, against the default's ~3,100).
bc_pretrain_fits_std: true
bc_pretrain_epochs: 20    # behaviour-cloning epochs of the warm start, before adversarial training unless bc_pretrain_after (EM for options: 10 rounds labelling by the nearest option mean, as k-means, then Viterbi); 0: none, as the paper. Measured on Hopper seed 1: without, stuck standing (~1,040) for 220 iterations; with 20, 2,604 at iteration 20 and 2,872 at 220
# Iterations of adversarial training before that warm start (0: it comes
# first). A warm-started policy acts like the expert from its first rollout,
# so the discriminator never sees what a fresh policy does (on Hopper it
# stands) and its reward can pay that above the expert's gait; delayed, the
# discriminator has seen it before the cloned policy moves on. Measured at
# 150 on Hopper (bench/results/README.md, "The learned reward as a
# product"): the policies hopped once cloned (seed 1: 3,281.8), but the
# reward forgot the standing and PPO from scratch on it stood.
bc_pretrain_after: 0
# Behaviour-cloning epochs over the demos after every PPO update of an
# adversarial algo (the low level's means and the high level, on the
# E-step's labels, with bc_lr; the std is left to AIRL's -log pi reward).
# A regulariser that keeps the policy near the demos while the reward is
# learned; 0: none (the paper). Measured at 1 on Hopper (bench/results/README.md): the
# deterministic policy becomes BC's (seed 1: 3,333-3,477 over iterations
# 500-1,500) while the discriminator is defeated (expert accuracy 0.00: the
# cloned means put the expert's actions where log pi is highest).
bc_interleave_epochs: 0
eval_every: 5             # iterations between evaluations (reference 5)
eval_episodes: 8          # deterministic episodes per evaluation (reference 8)
final_episodes: 20        # deterministic episodes of the final evaluation (result.yaml); more than 8 for a steadier figure
checkpoint_every: 10      # iterations between resumable checkpoints
threads: auto             # auto (every core) or N: the rollout slices (ppo.slice_envs) side by side, PPO's two levels side by side, the posterior beside PPO; results do not depend on it (each update stays on one LibTorch thread: nn/threads.h)

policy:                   # the SA hierarchical policy (nn/option_policy.h)
  options: 4              # N
  embedding: 40           # width of the option context matrix W_C
  heads: 1
  feed_forward: 50
  dropout: 0.0            # the reference's 0.2 (left on everywhere) would blur PPO's ratios
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
  activation: relu
  log_std: state          # a state-dependent log-std head, as the paper's low level
  log_std_init: -0.5      # below log_std_max: a log-std at the clamp has no gradient and stays there
  log_std_min: -20.0
  log_std_max: -1.0        # the reference: 0; sigma <= 0.37 measured better on Hopper (AIRL holds the std at this bound: evaluations 2,700-3,400 vs 2,300-3,000 at 0 over iterations 60-200, seed 0)
  mean_limit: 10.0

ppo:
  envs: 8                 # 8 x 512 = 4096 steps per iteration (reference 4096)
  slice_envs: 4           # environments per rollout slice: its own thread and random stream; results depend on it, not on threads (envs / slice_envs: the most threads a rollout uses)
  steps: 512
  epochs: 10              # reference 10
  minibatch: 256          # reference 256
  gamma: 0.99
  lambda: 0.95
  clip: 0.2
  # Separate Adam optimisers per level and the critic, kept across
  # iterations (the reference re-creates one shared Adam every iteration, at
  # 3e-4). 1e-4 measured steadier on Hopper against the moving learned
  # reward: seed 0, evaluations 2,750-3,210 over iterations 155-300 against
  # 2,380-2,770 at 3e-4.
  lr_high: 1.0e-4
  lr_low: 1.0e-4
  lr_critic: 1.0e-4
  # linear: to 0 at the last iteration (measured on Hopper, seed 0: final
  # 2,961 against 2,281 with constant, whose policy drifted late).
  lr_schedule: linear     # linear | constant
  max_grad_norm: 0.5
  value_clip: 0.0         # relative to the returns' spread; the reference's absolute 0.2 ignores the reward scale
  normalize_observations: true  # running statistics, saved in checkpoints (the reference has none)
  normalize_rewards: true # scale the learned reward by its running return std
  clip_actions: true

discriminator:
  hidden: [256, 256]      # reference (256, 256); one trunk with an output per (Z, Z') pair
  activation: relu
  # f(S, Z, Z') without the action, like AIRL's state-only reward (the
  # one that transfers to changed dynamics in AIRL's experiments).
  state_only: false
  # AIRL's shaped f = g + gamma h(S') - h(S) (h a potential of the state,
  # gamma ppo.gamma): h takes up the expert's value, so g can be a reward of
  # the task rather than the expert's advantage. The policy is paid the
  # shaped f; reward.pt holds h too, but its reward is g alone. AIRL's only.
  shaped: false

posterior:
  hidden: 64              # GRU, reference 2 layers of 64
  layers: 2

# Per-task settings: a section named after a task overrides the settings
# above when training that task (`task`, hairl_train --task, ~train's task).
walker2d:
  # The warm start fits the means only. Fitted (the default above), seed 1
  # stood (returns ~1,040 at iteration 120, tau 0.1) while D told the
  # samples apart by log pi; means only, seed 1 ended at 5,097.0 (97.5 % of
  # its demos), seed 0 at 4,217.5 (81.1 %) and seed 2 at 4,367.3 (83.8 %),
  # against 3,798.5 for seed 0 fitted at tau 1. On Hopper the means-only warm
  # start ended seed 0 at 2,540 against the fitted 3,331, so it is not the
  # default.
  bc_pretrain_fits_std: false
antpush:
  demo_steps: 10000       # the reference's n_demo for AntPush
  # The demos carry the composed expert's stages; the paper's demos are
  # unsegmented, so the E-step runs and is scored against them.
  demo_labels: check
  # Nearly the learned reward f alone (logit at tau 0.01, tau_H 0, measured
  # before airl_reward f, which is exactly that, existed): AIRL's
  # entropy term -tau log pi is what undoes the warm start here. With the
  # reference's softplus, -log(1 - D), the BC-warm-started policy (100 %
  # success) fell to 0 % by iteration 30-70 whatever the temperatures; with
  # logit at tau 0.1 later (seed 1 by 50, seed 0 by 110), and at a third of
  # the learning rate as fast; at tau 0.01, tau_H 0 seed 1 held 75-100 %
  # all run (bench/results/README.md, "AntPush: H-AIRL's imitation reward").
  airl_reward: logit
  airl_temperature: 0.01
  airl_option_temperature: 0
  # Absorbing states (f-alone's negative reward made an early fall pay) and
  # half the rollouts on the argmax option, as evaluated: 97 % success on
  # 100 episodes on each of 3 seeds, against 90-93 % without them, before
  # the rollout slices; with them, Table I's seeds 0-2 reached 89 %, 82 %
  # and 97 % (bench/results/README.md, "AntPush's Table I row with the
  # current code").
  absorbing: true
  argmax_option_envs: 4
  # Compute-limited budget (614,400 steps; the reference: 2,000 iterations,
  # 8.2 M); the learning rates anneal to 0 over it.
  iterations: 150
# antgoal is AntPush's ant alone, walking to goals (bench/transfer.sh's ant
# task), and antgoal_disabled its disabled variant: AntPush's imitation
# settings above, since the same ant loses its warm start the same way
# without them (shaped, state-only f, seed 0: evaluations 403-453 over
# iterations 5-20, then 133-193; with them 440-578 over iterations 75-150,
# final 508.2 against the demos' 576.3; bench/results/README.md, "The
# learned reward as a product").
antgoal: &ant_imitation
  demo_steps: 5000        # all of the 10 demo episodes' 4,745 steps
  airl_reward: logit
  airl_temperature: 0.01
  airl_option_temperature: 0
  absorbing: true
  argmax_option_envs: 4
  iterations: 150         # compute-limited, as AntPush's
antgoal_disabled: *ant_imitation
