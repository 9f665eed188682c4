# Trial against the authors' seed 1's late fall with argmax4_min_epochs1.yaml:
# there D told the policy's samples apart by log pi alone (accuracy 1.00)
# as the std bound fell from -1 to -2; here it falls half as far.
base: argmax4_min_epochs1.yaml
hopper:
  log_std_max_drop: 0.5
