#!/usr/bin/env python3
"""How far one trajectory region by region scales past this machine's 2 cores (issue 40,
deliverable 3): a model from the quantities measured on 2 threads.

    python3 bench/threads_model.py [DOMAINS_CSV [MODEL_CSV]]
        (defaults bench/results/domains.csv, bench/results/domain_model.csv)

Measured, per N (bulk box, packing fraction 0.1, 2 x 1 domains on 2 threads; the medians of
the rows of DOMAINS_CSV that have an idle share): the speed S2 against one sequential thread,
the share s2 of the threads' time spent waiting, and the share f2 of near events. From them:

    g  = S2 / (2 (1 - s2))         each thread's events against the sequential engine's (the
                                   bookkeeping's cost, and the caches' gain of a half box)
    w2 = s2 / ((1 - s2) f2)        the wait per near event, in the time of an event

For K threads on K domains cut in blocks (2 x 1, 2 x 2, 4 x 2, ... 8 x 8):

    f(K) = f2 x b(K) / b(2)        b: the boundary share of session 20's event log for that cut
                                   (MODEL_CSV; its rule counts fewer events near than the
                                   engine's depth-2 rule, in the same proportion for each cut)
    w(K) = w2 x H(K - 1)           a near event waits for the slowest of the K - 1 other domains
                                   (H: harmonic numbers, the mean of the largest of K - 1
                                   exponential lags against one)
    S(K) = K g / (1 + f(K) w(K))

Assumptions: g as measured on 2 threads (cores that do not share memory bandwidth more than
these two do), the waits independent between domains, no other cost of more threads (the
calendars of local slots that many domains need are not built: today each domain's calendar
has a slot per disk).
"""
import csv
import statistics
import sys

domains_csv = sys.argv[1] if len(sys.argv) > 1 else "bench/results/domains.csv"
model_csv = sys.argv[2] if len(sys.argv) > 2 else "bench/results/domain_model.csv"

measured = {}
for row in csv.DictReader(open(domains_csv)):
    if (row["kx"], row["kz"], row["threads"], row["phi"]) != ("2", "1", "2", "0.1") or not row.get("idle_share"):
        continue
    measured.setdefault(int(row["n"]), []).append(row)

shares = {}  # (n, domains) -> boundary share, packing fraction 0.1 (the first block of rows per n)
for row in csv.DictReader(open(model_csv)):
    key = (int(row["n"]), int(row["domains"]))
    if row["family"] == "bulk" and key not in shares:
        shares[key] = float(row["boundary_share"])


def harmonic(k):
    return sum(1.0 / j for j in range(1, k + 1))


threads = [2, 4, 8, 16, 32, 64]
print("| N | runs | S2 | idle s2 | near f2 | g | w2 (events) | " + " | ".join(f"K = {k}" for k in threads) + " |")
print("|---|---|---|---|---|---|---|" + "---|" * len(threads))
for n, rows in sorted(measured.items()):
    s_2 = statistics.median(float(r["rate_ratio"]) for r in rows)
    idle = statistics.median(float(r["idle_share"]) for r in rows)
    near = statistics.median(float(r["near_share"]) for r in rows)
    g = s_2 / (2 * (1 - idle))
    w_2 = idle / ((1 - idle) * near)
    cells = []
    for k in threads:
        f = near * shares[(n, k)] / shares[(n, 2)]
        cells.append(f"{k * g / (1 + f * w_2 * harmonic(k - 1)):.1f}")
    print(f"| 10^{len(str(n)) - 1} | {len(rows)} | {s_2:.2f} | {idle:.3f} | {near:.4f} | {g:.2f} | {w_2:.1f} | "
          + " | ".join(cells) + " |")
