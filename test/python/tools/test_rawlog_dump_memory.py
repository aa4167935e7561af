"""rawlog_dump on mutated rawlogs: a corrupt length ends the stream with an ERROR line instead of
allocating gigabytes (it caps its memory at what it has loaded plus a budget for the file), and
where MRPT's deserializer crashes on a corrupt entry the reader keeps what came before."""
import gzip
import os
import pathlib
import random
import resource
import subprocess

from laser_moving_obstacles.datasets.errors import DatasetError
from laser_moving_obstacles.datasets.rawlog import find_helper, read_rawlog

REPOSITORY = pathlib.Path(__file__).resolve().parents[3]
RAWLOG = (pathlib.Path(os.environ.get('LMO_SHARED', REPOSITORY.parent / 'shared')) / 'data' / 'real'
          / 'uwb_ro-localization_demo.rawlog')
MUTANTS = 120
MAX_RESIDENT_KB = 600 * 1024  # the clean file needs about 100 MB; unlimited, one mutant took 773 MB


def test_mutated_rawlogs_end_with_an_error_line_within_bounded_memory(tmp_path):
    data = gzip.decompress(RAWLOG.read_bytes())
    random.seed(7)
    helper = find_helper()
    crashed = 0
    for k in range(MUTANTS):
        mutated = bytearray(data)
        for _ in range(random.randint(1, 8)):
            mutated[random.randrange(len(mutated))] = random.randrange(256)
        path = tmp_path / ('mutant%03d.rawlog' % k)
        path.write_bytes(gzip.compress(bytes(mutated)))
        completed = subprocess.run([helper, str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
        lines = completed.stdout.decode('utf-8', 'replace').rstrip().splitlines()
        if completed.returncode >= 0:
            assert completed.returncode in (0, 3), (path, completed.returncode, completed.stderr[-300:])
            assert lines[-1].startswith('END ') or lines[-1].startswith('ERROR '), (path, lines[-1])
        crashed += completed.returncode < 0
        try:
            log = read_rawlog(path, helper)
            # Every scan the helper wrote before it stopped is read.
            assert len(log.scans) == sum(line.startswith('SCAN ') for line in lines), path
        except DatasetError as error:
            assert str(path) in str(error)
        path.unlink()
    assert resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss <= MAX_RESIDENT_KB
