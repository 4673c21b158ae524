"""Many instances, interleaved instances, threads, library load/unload (checklist section 8)."""

import ctypes
import pathlib
import threading

import numpy as np

from conftest import Slave, run_python

H = 2e-4


def _solo(slave_factory, output_vrs, reals, n=6):
    s = slave_factory(name="solo")
    s.init(stop=0.01, reals=reals)
    rows = s.run(output_vrs, 0.0, H, n)
    s.free()
    return rows


def test_interleaved_instances_equal_solo_runs(slave_factory, output_vrs, vrs):
    pa = {vrs["shaft.speed"]: 9000.0, vrs["unbalance_scale"]: 1.0}
    pb = {vrs["shaft.speed"]: 12000.0, vrs["unbalance_scale"]: 3.0, vrs["alford_scale"]: 0.5}
    a, b = slave_factory(name="a"), slave_factory(name="b")
    a.init(stop=0.01, reals=pa)
    b.init(stop=0.01, reals=pb)
    rows_a, rows_b = [], []
    for k in range(6):
        a.fmu.doStep(k * H, H)
        b.fmu.doStep(k * H, H)
        rows_a.append(a.fmu.getReal(output_vrs))
        rows_b.append(b.fmu.getReal(output_vrs))
    assert np.array_equal(np.array(rows_a), _solo(slave_factory, output_vrs, pa))
    assert np.array_equal(np.array(rows_b), _solo(slave_factory, output_vrs, pb))
    assert a.fmu.getReal([vrs["shaft.speed"]]) == [9000.0]
    assert b.fmu.getReal([vrs["shaft.speed"]]) == [12000.0]


def test_two_threads_equal_solo_runs(slave_factory, output_vrs, vrs):
    params = [{vrs["shaft.speed"]: 8000.0}, {vrs["shaft.speed"]: 11000.0, vrs["unbalance_scale"]: 2.0}]
    slaves = [slave_factory(name=f"thread{i}") for i in range(2)]
    for s, p in zip(slaves, params):
        s.init(stop=0.01, reals=p)
    results = [None, None]

    def work(i):
        results[i] = slaves[i].run(output_vrs, 0.0, H, 6)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r, p in zip(results, params):
        assert np.array_equal(r, _solo(slave_factory, output_vrs, p))


def test_fifty_instances_alive_at_once(slave_factory, output_vrs, vrs):
    slaves = [slave_factory(name=f"i{k}") for k in range(50)]
    assert all(s.ok for s in slaves)
    for k, s in enumerate(slaves):
        s.init(stop=0.01, reals={vrs["shaft.speed"]: 5000.0 + 10.0 * k})
    for s in slaves:
        s.fmu.doStep(0.0, H)
    for k, s in enumerate(slaves):
        assert s.fmu.getReal([vrs["shaft.speed"]]) == [5000.0 + 10.0 * k]
        assert np.all(np.isfinite(s.fmu.getReal(output_vrs)))


def _rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def test_fifty_sequential_instantiate_free_cycles(unzipdir, model_description):
    s = Slave(unzipdir, model_description, name="cycles", logging_on=False)
    s.fmu.fmi2FreeInstance(s.component)
    s.component = None
    uri = pathlib.Path(unzipdir, "resources").as_uri().encode()
    rss = []
    for k in range(50):
        comp = s.fmu.fmi2Instantiate(b"cycle", 1, model_description.guid.encode(), uri,
                                     ctypes.byref(s.callbacks), 0, 0)
        assert comp is not None
        s.fmu.component = comp
        s.fmu.setupExperiment(startTime=0.0, stopTime=0.01)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        s.fmu.doStep(0.0, H)
        s.fmu.fmi2FreeInstance(comp)
        rss.append(_rss_kib())
    s.free()
    # Flat RSS: the last 25 cycles grow by less than 2 MiB.
    assert rss[-1] - rss[24] < 2048, rss


def test_twenty_load_unload_cycles(unzipdir):
    code = """
        import sys
        from fmpy import read_model_description
        from conftest import Slave
        unzipdir = sys.argv[1]
        md = read_model_description(unzipdir)
        outputs = [v.valueReference for v in md.modelVariables if v.causality == 'output']
        first = None
        for k in range(20):
            s = Slave(unzipdir, md, name='cycle%d' % k)   # dlopen
            assert s.ok
            s.init(stop=0.01)
            rows = s.run(outputs, 0.0, 2e-4, 2).tolist()
            first = first or rows
            assert rows == first
            s.free()                                     # fmi2FreeInstance + dlclose
        print('ok')
    """
    r = run_python(code, unzipdir)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
