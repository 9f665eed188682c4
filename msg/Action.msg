# A command for the simulator: one value per actuator, in the order of
# ~get_info's actuator_names.
Header header                    # the policy copies the observation's header
float64[] action
int32 option                     # option that chose it; -1 when there is none
float64[] option_probabilities   # high-level distribution; empty when none
