"""``rpnn oracle``: the exact optimal path of one problem."""

from __future__ import annotations

import argparse
import json

from rpnn.commands import summary
from rpnn.commands._args import point


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "oracle",
        help=summary("oracle"),
        description="Compute the exact optimal path of a point robot among occupied cells.",
    )
    p.add_argument("--map", required=True, help="map file: .png (RGB or black/white), .map, .npy")
    p.add_argument("--start", type=point, help="start X,Y in cell units")
    p.add_argument("--goal", type=point, help="goal X,Y in cell units")
    p.add_argument("--scen", help="Moving AI .scen file (with --index)")
    p.add_argument("--index", type=int, help="scenario index in --scen")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", help="write a PNG of the map and the path")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.maps.io import load_problem
    from rpnn.oracle import shortest_path

    problem = load_problem(
        args.map,
        start_xy=args.start,
        goal_xy=args.goal,
        scen_path=args.scen,
        scen_index=args.index,
    )
    result = shortest_path(problem)
    if args.plot:
        from rpnn.viz import save_problem_figure

        save_problem_figure(args.plot, problem, path_xy=result.path_xy)
    if args.json:
        record = {"start": list(problem.start_xy), "goal": list(problem.goal_xy)}
        record.update(result.to_dict())
        print(json.dumps(record))
    else:
        print(
            f"cost {result.cost:.6f}  vertices {len(result.path_xy)}  "
            f"time {1e3 * result.time_s:.2f} ms"
        )
        for x, y in result.path_xy:
            print(f"  {x:.4f},{y:.4f}")
    return 0
