#!/usr/bin/env python3
"""Are the layouts the extended planner calls impossible really locked?

    .venv/bin/python bench/locked_layouts.py [--seeds 5] [--step-degrees 0.25]

For the ``hard`` sweep's families (held-out seeds from 70000, as in
``bench/extended_closed_loop.py``), plans each layout with the extended
planner, and for every layout it does not clear searches densely, in this
script's own geometry, for a first push that could meet the paper's
conditions: every object, headings every ``--step-degrees``, and for
relocations every distance from 5 mm to 5 R_MR in 5 mm steps. A candidate
here needs only the necessary conditions (the path, Condition 3, is not
checked):

- the start place S = c - u (r + R_MR): F_MR there inside the territory and
  clear of every other object (every kind of push needs it);
- an out or group push: every object that the corridor (width
  max(2 r, 2 R_MR), from c along u to the line) meets lies ahead, within the
  robot's front band, |lateral| <= R_MR - r_j, so that it could be carried;
- a relocation by d: the corridor from c to c + d u clear of every other
  object, the object's disc there inside the territory and clear, and F_MR
  behind it inside the territory and clear (where the next path starts).

A layout with no such candidate is locked: no plan whose pushes all meet the
conditions can start, at this resolution, whatever the search. Each is
counted twice: under the paper's conditions alone, and with the rule the
planner adds beyond them (the robot's way from S to the object, a band as
wide as its footprint, clear of other objects; docs/planning.md). Circle territories
only (the hard sweep's); a plan stuck after some pushes is listed, not
examined.
"""

from __future__ import annotations

import argparse

import numpy as np

import terraclean
from terraclean.experiments.sweeps import sweep

FIRST_SEED = 70000


def candidates(scenario: terraclean.Scenario, step_degrees: float, body_band: bool) -> dict[str, int]:
    """Headings (over all objects) that pass the start place, and of them those
    with an out/group or a relocation candidate."""
    data = scenario.to_dict()
    circle = data["territory"]["circle"]
    centre, radius_t = np.array(circle["center"], dtype=float), float(circle["radius"])
    r_mr = float(data["robot"]["maneuver_radius"])
    footprint = data["robot"]["footprint"]
    half_width = footprint["width"] / 2.0
    positions = np.array([o["position"] for o in data["objects"]], dtype=float) - centre
    radii = np.array([o["radius"] for o in data["objects"]], dtype=float)
    angles = np.radians(np.arange(0.0, 360.0, step_degrees))
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)  # (H, 2)
    lateral_axis = np.stack([-u[:, 1], u[:, 0]], axis=1)
    distances = np.arange(0.005, 5 * r_mr + 1e-12, 0.005)
    counts = {"start_free": 0, "out_or_group": 0, "relocation": 0}
    for i, (c, r) in enumerate(zip(positions, radii)):
        others = np.delete(np.arange(len(radii)), i)
        oc, orad = positions[others], radii[others]
        start = c - u * (r + r_mr)  # (H, 2)
        inside = np.linalg.norm(start, axis=1) <= radius_t - r_mr
        clear = (np.linalg.norm(start[:, None, :] - oc[None], axis=2) >= r_mr + orad[None]).all(axis=1)
        free = inside & clear
        if body_band:
            # The robot's way from S to the object, a band as wide as its footprint (the project's rule beyond the paper).
            along = ((oc - c) @ u.T).T + (r + r_mr)  # (H, M): offsets from S along u
            across = np.abs(((oc - c) @ np.stack([-u[:, 1], u[:, 0]], axis=1).T).T)
            dx = np.maximum(np.maximum(-along, 0.0), along - (r + r_mr))
            dy = np.maximum(across - half_width, 0.0)
            free &= ~(np.hypot(dx, dy) < orad).any(axis=1)
        counts["start_free"] += int(free.sum())
        if not free.any():
            continue
        half = max(r, r_mr)
        s = ((oc - c) @ u.T).T  # (H, M): the others' offsets along u
        lat = ((oc - c) @ lateral_axis.T).T  # (H, M): and across it
        # Distance from c to the line along u (inside a circle about the origin).
        b = c @ u.T
        length = -b + np.sqrt(b * b - (c @ c - radius_t * radius_t))  # (H,)

        def meets(extent):  # (H,) or (H, D) corridor lengths -> discs met, (H, M) or (H, D, M)
            extent = np.asarray(extent)
            sj = s if extent.ndim == 1 else s[:, None, :]
            lj = lat if extent.ndim == 1 else lat[:, None, :]
            extent = extent[..., None]
            dx = np.maximum(np.maximum(-sj, 0.0), sj - extent)
            dy = np.maximum(np.abs(lj) - half, 0.0)
            return np.hypot(dx, dy) < orad

        met = meets(length)  # (H, M)
        carriable = (s > 0) & (np.abs(lat) <= r_mr - orad)
        out = free & ~(met & ~carriable).any(axis=1)
        counts["out_or_group"] += int(out.sum())
        corridor_clear = ~meets(np.broadcast_to(distances, (len(angles), len(distances)))).any(axis=2)  # (H, D)
        final = c[None, None] + u[:, None, :] * distances[None, :, None]  # (H, D, 2)
        final_inside = np.linalg.norm(final, axis=2) <= radius_t - r
        final_clear = (np.linalg.norm(final[:, :, None, :] - oc[None, None], axis=3) >= r + orad).all(axis=2)
        robot_after = start[:, None, :] + u[:, None, :] * distances[None, :, None]
        robot_inside = np.linalg.norm(robot_after, axis=2) <= radius_t - r_mr
        robot_clear = (np.linalg.norm(robot_after[:, :, None, :] - oc[None, None], axis=3) >= r_mr + orad).all(axis=2)
        relocation = free[:, None] & corridor_clear & final_inside & final_clear & robot_inside & robot_clear
        counts["relocation"] += int(relocation.any(axis=1).sum())
    return counts


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=5, help="held-out seeds per hard family (default: 5)")
    parser.add_argument("--step-degrees", type=float, default=0.25)
    args = parser.parse_args()
    total = impossible = 0
    locked = {False: 0, True: 0}
    print(f"{'family':>6} {'seed':>6} {'plan':>10}   start free, out/group, relocation headings: "
          "paper's conditions | with the body band")
    for k, family in enumerate(sweep("hard")):
        for seed in range(FIRST_SEED, FIRST_SEED + args.seeds):
            scenario = terraclean.generate(seed=seed, **family)
            plan = terraclean.plan(scenario, algorithm="extended")
            total += 1
            if plan.outcome == "cleared":
                continue
            impossible += 1
            if plan.to_dict()["pushes"]:
                print(f"{k:>6} {seed:>6}: stuck after {len(plan.pushes)} pushes (only the start is examined here)")
                continue
            row = []
            for body_band in (False, True):
                found = candidates(scenario, args.step_degrees, body_band)
                locked[body_band] += int(found["out_or_group"] == 0 and found["relocation"] == 0)
                row.append(f"{found['start_free']:>5} {found['out_or_group']:>5} {found['relocation']:>5}")
            print(f"{k:>6} {seed:>6} {plan.outcome:>10}   {row[0]} | {row[1]}")
    print(f"\n{total} layouts; the extended plan clears {total - impossible}. Of the {impossible} it does not, "
          f"with no first push meeting the necessary conditions at {args.step_degrees} degrees: "
          f"{locked[False]} under the paper's conditions alone, {locked[True]} with the project's body band "
          "(the robot's way from its start place to the object, as wide as its footprint, clear of other objects)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
