# sim_node parameters for the hopper task (loaded into ~ by launch/sim.launch).
task: hopper              # hopper | walker2d | ant | antgoal | antpush | patrol | hopper_heavy_torso | antgoal_disabled
model: ""             # MJCF path; "" uses the package's models/hopper.xml
seed: 0               # fixes every episode's random start
mode: lockstep        # lockstep: one step per action / ~step; realtime: own clock
real_time_factor: 1.0 # realtime mode: simulated / wall seconds; 0 = unbounded
publish_rate: 0.0     # joint_states and tf rate in Hz of simulated time; 0 = every step
auto_reset: true      # start the next episode as soon as one ends
resend_timeout: 0.5   # lockstep: repeat an unanswered observation after this many wall seconds; 0 = never
publish_tf: true      # world -> every body
world_frame: world
frame_prefix: ""      # prepended to body frame names (several robots in one tf tree)
