"""The stages release the GIL: Python code runs while a stage computes, and stages on
several threads give the results of one thread."""

import threading
import time

import facegear


def test_python_runs_while_a_stage_computes():
    pair = facegear.Pair.default()
    done = threading.Event()
    box = {}

    def stage():
        # The loaded wear life (about 1.7 s); the Hertz one now takes under 0.2 s.
        box["r"] = pair.wear(cycles=[1e6])
        done.set()

    t = threading.Thread(target=stage)
    start = time.perf_counter()
    t.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - start
    # The stage takes over a second; a held GIL would let the loop tick a few
    # times only (at the interpreter's switch interval, it would not sleep-wake).
    assert elapsed > 0.2
    assert ticks > 0.25 * elapsed / 0.001 * 0.2, (ticks, elapsed)
    assert box["r"].to_dict()["pinion_wear_max_um"][0] > 0


def test_threads_give_one_threads_results():
    pair = facegear.Pair.default()
    des = [0.01 * k for k in range(8)]
    serial = [pair.tca(de=d).to_dict() for d in des]
    out = [None] * len(des)

    def work(i):
        out[i] = pair.tca(de=des[i]).to_dict()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(des))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == serial
