#!/usr/bin/env python3
"""Reads a ROS 1 bag with Debian's python3-rosbag (the reference reader: every message deserialized
with the class genpy builds from the bag's own definition, its md5sum checked) and writes each
message again with rosbag's own writer: ros1_bag_rewrite.py IN OUT COMPRESSION (none, bz2, lz4).
Prints one line per topic: the topic, its type, its md5sum and its message count."""
import sys

import rosbag


def main():
    source, target, compression = sys.argv[1:4]
    counts = {}
    with rosbag.Bag(source) as bag_in, rosbag.Bag(target, "w", compression=compression) as bag_out:
        for topic, message, stamp, header in bag_in.read_messages(return_connection_header=True):
            bag_out.write(topic, message, stamp, connection_header=header)
            key = (topic, message._type, message._md5sum)
            counts[key] = counts.get(key, 0) + 1
    for (topic, type_name, md5), count in sorted(counts.items()):
        print(topic, type_name, md5, count)


if __name__ == "__main__":
    main()
