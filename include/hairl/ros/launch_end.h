// Ending the roslaunch a node runs under. A node marked required="true"
// ends its launch when it exits, but roslaunch then prints a red "REQUIRED
// process has died!" even for a clean exit; a node that finished what it
// was asked to do asks its roslaunch to shut down instead, as Ctrl-C does.
#pragma once

namespace hairl {

// Sends SIGINT to this process's parent when the parent is roslaunch (its
// command line runs `roslaunch`) and returns true; returns false, doing
// nothing, under rosrun, rostest or a shell.
bool end_launch();

}  // namespace hairl
