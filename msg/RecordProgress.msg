# A ~record_demos recording: one message per finished episode, and one when
# the bag is closed.
Header header
string bag
uint32 episodes     # whole episodes recorded so far
uint32 wanted
uint64 steps
bool done           # the bag is closed and complete
string message
