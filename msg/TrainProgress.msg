# One iteration of a ~train run, and (done: true) its end.
Header header
string run_id              # the run's output folder
int32 iteration
int32 iterations
uint64 env_steps
float64 seconds            # training time over every session of the run
float64 steps_per_second
float64 train_return       # mean return of the rollout's finished episodes (NaN: none)
bool evaluated             # eval_* hold a fresh deterministic evaluation
float64 eval_return
float64 eval_std
float64 best_return        # best evaluation so far (best.pt)
float64 demo_return        # the training demos' mean return (NaN: no rewards in the bags)
float64 expert_accuracy    # discriminator, on the update's samples after it (NaN when it did not train)
float64 policy_accuracy
float64 discriminator_loss
float64 posterior_loss
float64 bc_loss
float64 imitation_reward   # mean learned reward of the rollout (terminal steps include the absorbing state's value)
float64 absorbing_reward   # the learned reward per step after a termination (NaN without absorbing)
float64 loss_high
float64 loss_low
float64 loss_value
float64 approx_kl
# Seconds of this iteration by phase.
float64 time_rollout
float64 time_e_step
float64 time_discriminator
float64 time_posterior
float64 time_ppo
float64 time_evaluation
bool done                  # the run ended (finished, stopped or failed)
bool success               # with done: finished or stopped cleanly
string message
