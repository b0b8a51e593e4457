"""The `irb140` subcommands of the environment package: `plan` (the lap's planners and
their feasibility) and `simulate` (the paper's scenarios). `irb140_env.cli` assembles
them with those other packages register."""

from .plan import add_parser as add_plan_parser
from .simulate import add_parser as add_simulate_parser

__all__ = ["add_plan_parser", "add_simulate_parser"]
