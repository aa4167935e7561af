"""rawlog_dump on mutated rawlogs: a corrupt length ends the stream with an ERROR line instead of
allocating gigabytes (it caps its memory at what it has loaded plus a budget for the file), and
where MRPT's deserializer crashes on a corrupt entry the reader keeps what came before."""
import gzip
import random
import resource
import subprocess

from laser_moving_obstacles.datasets.errors import DatasetError
from laser_moving_obstacles.datasets.rawlog import find_helper, read_rawlog

from file_mutations import overwrite_bytes
from tool_runs import REAL

RAWLOG = REAL / 'uwb_ro-localization_demo.rawlog'
MUTANTS = 120
SEED = 7
MAX_RESIDENT_KB = 600 * 1024  # the clean file needs about 100 MB; unlimited, one mutant took 773 MB


def test_mutated_rawlogs_end_with_an_error_line_within_bounded_memory(tmp_path):
    data = gzip.decompress(RAWLOG.read_bytes())
    rng = random.Random(SEED)
    helper = find_helper()
    crashed = 0
    for k in range(MUTANTS):
        mutated, _ = overwrite_bytes(rng, data)
        path = tmp_path / ('mutant%03d.rawlog' % k)
        path.write_bytes(gzip.compress(mutated))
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
