#!/usr/bin/python3
"""Counts the test cases in a folder of JUnit XML files and prints 'N passed, N failed'.

Exits 1 when a case failed or errored, or when no case ran at all.
"""
import os
import sys
import xml.etree.ElementTree as ElementTree


def count_cases(results_dir):
    passed, failed, skipped = 0, [], 0
    for root, _, files in os.walk(results_dir):
        for name in sorted(files):
            if not name.endswith('.xml'):
                continue
            path = os.path.join(root, name)
            try:
                tree = ElementTree.parse(path)
            except ElementTree.ParseError as error:
                failed.append('%s (unreadable result file: %s)' % (name, error))
                continue
            for case in tree.iter('testcase'):
                label = '%s.%s' % (case.get('classname', name), case.get('name', '?'))
                if case.find('failure') is not None or case.find('error') is not None:
                    failed.append(label)
                elif case.find('skipped') is not None:
                    skipped += 1
                else:
                    passed += 1
    return passed, failed, skipped


def main():
    results_dir = sys.argv[1]
    passed, failed, skipped = count_cases(results_dir)
    for label in failed:
        print('FAILED: %s' % label)
    if passed + len(failed) == 0:
        print('no test case ran (no results in %s)' % results_dir)
    line = '%d passed, %d failed' % (passed, len(failed))
    if skipped:
        line += ', %d skipped' % skipped
    print(line)
    return 1 if failed or passed == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
