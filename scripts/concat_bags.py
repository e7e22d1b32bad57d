#!/usr/bin/env python3
"""Writes the bags one after the other into one bag: each bag's messages (bag time and
header stamp) are shifted to start one period after the previous bag's last message,
so that the frames of synth_scene bags of different seeds follow each other at their
own rate instead of sharing stamps.
Usage: /usr/bin/python3 scripts/concat_bags.py OUT.bag PERIOD_S IN.bag..."""
import sys

import rosbag
import rospy


def main(out_path, period_s, in_paths):
    period = rospy.Duration.from_sec(period_s)
    next_start = None
    with rosbag.Bag(out_path, "w") as out:
        for path in in_paths:
            with rosbag.Bag(path) as bag:
                first = bag.get_start_time()
                shift = rospy.Duration(0) if next_start is None else next_start - rospy.Time.from_sec(first)
                last = None
                for topic, msg, t in bag.read_messages():
                    if hasattr(msg, "header"):
                        msg.header.stamp += shift
                    out.write(topic, msg, t + shift)
                    last = t + shift
            if last is None:
                print(f"concat_bags: {path} holds no message", file=sys.stderr)
                return 2
            next_start = last + period
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    sys.exit(main(sys.argv[1], float(sys.argv[2]), sys.argv[3:]))
