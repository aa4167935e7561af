"""Whether two builds of process_bag give the same detector output on the shared real recordings:
each recording through both, every scan topic, default parameters, and the output bags compared
message by message, byte for byte. A change that is meant to keep the detector's behaviour (a
refactoring, a speed-up) is checked with it:

    scripts/compare_outputs OTHER_WORKSPACE/devel/lib/laser_moving_obstacles/process_bag

prints one line per recording and topic, and exits 1 when any message differs."""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

import rosbag

from .real_recordings import real_data_directory


def run_process_bag(process_bag, recording, output):
    """Runs process_bag over every scan topic of the recording; raises CalledProcessError."""
    subprocess.run([process_bag, '--input', recording, '--output', output, '--all-scan-topics'],
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=True)


def serialized_messages(bag_path):
    """{topic: [serialized message, ...]} in the bag's order."""
    messages = {}
    with rosbag.Bag(bag_path) as bag:
        for topic, message, _ in bag.read_messages(raw=True):
            messages.setdefault(topic, []).append(message[1])
    return messages


def differing_messages(reference, candidate):
    """[(topic, reference count, candidate count, differing messages)] of two output bags."""
    rows = []
    for topic in sorted(set(reference) | set(candidate)):
        old, new = reference.get(topic, []), candidate.get(topic, [])
        differing = sum(a != b for a, b in zip(old, new)) + abs(len(old) - len(new))
        rows.append((topic, len(old), len(new), differing))
    return rows


def compare(reference_binary, candidate_binary, recordings, work_dir):
    """Prints the comparison; returns the number of differing messages."""
    total = 0
    for recording in recordings:
        name = os.path.splitext(os.path.basename(recording))[0]
        outputs = []
        for label, binary in (('reference', reference_binary), ('candidate', candidate_binary)):
            output = os.path.join(work_dir, '%s.%s.bag' % (name, label))
            run_process_bag(binary, recording, output)
            outputs.append(serialized_messages(output))
        for topic, old_count, new_count, differing in differing_messages(*outputs):
            total += differing
            print('%-52s %-28s %5d / %5d messages, %s' % (name, topic, old_count, new_count,
                                                          'identical' if not differing else '%d differ' % differing))
    return total


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('reference', help='the process_bag to compare against (another build)')
    parser.add_argument('--candidate', default='process_bag',
                        help="this build's process_bag (default: process_bag on PATH)")
    parser.add_argument('--recordings', nargs='+',
                        help='bags to run (default: every bag in ../shared/data/real)')
    args = parser.parse_args(argv)
    recordings = args.recordings or sorted(glob.glob(os.path.join(real_data_directory(), '*.bag')))
    if not recordings:
        print('no recordings found in %s' % real_data_directory(), file=sys.stderr)
        return 1
    try:
        with tempfile.TemporaryDirectory(prefix='lmo_compare_') as work_dir:
            differing = compare(args.reference, args.candidate, recordings, work_dir)
    except (OSError, subprocess.CalledProcessError, rosbag.ROSBagException) as error:
        detail = getattr(error, 'stderr', None)
        print('%s%s' % (error, ': ' + detail.decode(errors='replace').strip().splitlines()[-1] if detail else ''),
              file=sys.stderr)
        return 1
    print('identical output' if not differing else '%d messages differ' % differing)
    return 1 if differing else 0


if __name__ == '__main__':
    sys.exit(main())
