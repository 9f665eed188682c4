"""Writes the MJCF that the H-AIRL authors' maze_env.py builds for AntPush.

    python3 maze_env_xml.py REFERENCE_ANTPUSH_DIR OUTPUT.xml

Runs the authors' MazeEnv constructor itself (maze_id "Push", scaling 8,
as _AntMazeEnv passes them) with stand-ins for what this machine lacks
(gym, numpy) and for the ant class, whose only part here is the path of
the model file MazeEnv writes: the test compiles that file beside
models/antpush.xml and compares the two.
"""
import importlib.util
import shutil
import sys
import types

reference, output = sys.argv[1], sys.argv[2]

# maze_env.py needs gym.Env as a base class and numpy.zeros for its view
# buffer; neither matters to the model it writes.
sys.modules["gym"] = types.SimpleNamespace(Env=object)
sys.modules["numpy"] = types.SimpleNamespace(zeros=lambda *a, **k: None)
package = types.ModuleType("antpush")
package.__path__ = [reference]
sys.modules["antpush"] = package


def load(name):
    spec = importlib.util.spec_from_file_location(
        "antpush." + name, reference + "/" + name + ".py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["antpush." + name] = module
    spec.loader.exec_module(module)
    return module


load("maze_env_utils")
maze_env = load("maze_env")
maze_env.MODEL_DIR = reference


class ModelFile:
    FILE = "ant.xml"

    def __init__(self, file_path=None, **kwargs):
        shutil.copy(file_path, output)


class PushMaze(maze_env.MazeEnv):
    MODEL_CLASS = ModelFile


PushMaze(maze_id="Push", n_bins=0, observe_blocks=False,
         put_spin_near_agent=False, top_down_view=True,
         manual_collision=False, maze_size_scaling=8)
