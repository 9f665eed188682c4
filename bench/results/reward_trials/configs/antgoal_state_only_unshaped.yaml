# Reward trial (antgoal, for antgoal_disabled): config/hairl_shaped.yaml's
# state-only g(S, Z, Z') without the potential, f = g. Antgoal's progress
# reward, (d(S) - d(S')) / dt, is itself nearly a potential's difference,
# so the shaped form's h can carry all of it and leave g paying a standing
# ant about what it pays the demos; unshaped, f has to carry the progress
# itself (the goal's offset and the ant's velocity are in the state).
base: ../../../../config/hairl_shaped.yaml
discriminator:
  shaped: false
