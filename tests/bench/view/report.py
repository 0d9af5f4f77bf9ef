"""The tables of tests/bench/view/run.sh, from the JSON that client.mjs and bench_view_publisher print.
   report.py latency SYNTH0.json SYNTH3.json PUBLISHER.out DDSPERF_POSE.json DDSPERF_SCAN.json
   report.py live LIDAR ZERO.json THREE.json RIGS.json [LIDAR ...]
   report.py latejoin MODEL.out NFT.txt LABEL JOIN.json [LABEL JOIN.json ...]"""
import json
import os
import re
import sys

TYPES = ("scan", "tile", "pose", "health", "thermal_image")


def load(path):
    with open(path) as f:
        return json.loads(f.read().strip().splitlines()[-1])


def fmt(x, digits=2):
    return "-" if x is None else f"{x:.{digits}f}"


def cpu_lines(zero, three):
    base, loaded = zero["gateway_cpu_percent"], three["gateway_cpu_percent"]
    n = three["clients"]
    print(f"   gateway CPU, % of one core over {three['window_s']:.0f} s: 0 clients {base:.2f}, {n} clients "
          f"{loaded:.2f} -> {(loaded - base) / n:.2f} per client (target <= 5)")


def mbit(bytes_, seconds):
    return bytes_ * 8 / seconds / 1e6


def bandwidth_table(three):
    s = three["window_s"]
    print(f"   per client, Mbit/s (bytes of WebSocket messages received; target <= 4 at the Mid-70 rate):")
    print("     client   total |" + "".join(f" {t:>13}" for t in TYPES) + "        other")
    for i, c in enumerate(three["per_client"]):
        other = c["bytes"] - sum(c["by_type"].get(t, {}).get("bytes", 0) for t in TYPES)
        cells = "".join(f" {mbit(c['by_type'].get(t, {}).get('bytes', 0), s):13.3f}" for t in TYPES)
        print(f"     {i:>6} {mbit(c['bytes'], s):7.3f} |{cells} {mbit(other, s):12.3f}")
    c = three["per_client"][0]
    rates = "  ".join(f"{t} {c['by_type'].get(t, {}).get('frames', 0) / s:.1f}/s" for t in TYPES)
    print(f"     messages of client 0: {rates}")
    ours = sum(c["bytes"] for c in three["per_client"])
    print(f"   cross-check: the clients received {ours} B, GET /api/clients bytes_sent grew by "
          f"{three['gateway_bytes_sent']} B over the window (pongs and window edges differ)")
    tiles = three.get("tiles_of_client_0") or []
    if tiles:
        bins = [0.0] * (int(s) + 1)
        for t in tiles:
            bins[min(int(t["t_s"]), len(bins) - 1)] += t["bytes"]
        ages = sorted(t["age_ms"] for t in tiles)
        print(f"   page 0's tiles per second of the window, Mbit/s: {' '.join(f'{b * 8 / 1e6:.2f}' for b in bins[:int(s)])}; "
              f"their age in the gateway p50 {ages[len(ages) // 2]:.0f} ms, max {ages[-1]:.0f} ms")
    counters = three.get("gateway_counters") or []
    if counters:
        k = counters[0]
        print(f"   page 0's queue over the window: tiles sent {k['tiles_sent']}, replaced while waiting "
              f"{k['tiles_replaced']}, held by the tile budget {k['tiles_paced']} times; scans/previews dropped "
              f"{k['droppable_dropped']}")


def scan_sizes(three):
    z = three["scan_sizes"]
    if z["frames"]:
        print(f"   scans: {z['points'] / z['frames']:.0f} points, {z['payload_bytes'] / z['frames'] / 1e3:.1f} kB "
              f"Draco each = {z['payload_bytes'] / z['points']:.2f} B/point")


def latency(args):
    zero, three = load(args[0]), load(args[1])
    pub, dp_pose, dp_scan = load(args[2]), load(args[3]), load(args[4])
    print(f"   publisher: {pub['scans_written']} scans ({pub['scan_points_mean']:.0f} points, "
          f"{pub['scan_bytes_mean'] / 1e3:.1f} kB = {pub['scan_bytes_per_point']:.2f} B/point) and "
          f"{pub['poses_written']} poses in {pub['seconds']:.0f} s")
    print(f"   latency, ms, {three['clients']} clients, {three['window_s']:.0f} s "
          f"(client clock = gateway clock: ping offset {fmt(three['clock']['offset_p50_ms'], 3)} ms, "
          f"round trip {fmt(three['clock']['rtt_p50_ms'], 3)} ms)")
    print("     message  count | DDS->gateway p50   p99 | gateway->client p50   p99 | publish->client p50   p99 "
          "(target p50 <= 20) | ddsperf one-way p50   p99 (size)")
    for kind, dp in (("scan", dp_scan), ("pose", dp_pose)):
        l = three["latency"][kind]
        print(f"     {kind:<7} {l['total']['count']:6d} | {fmt(l['dds_to_gateway']['p50_ms']):>16} "
              f"{fmt(l['dds_to_gateway']['p99_ms']):>5} | {fmt(l['gateway_to_client']['p50_ms']):>19} "
              f"{fmt(l['gateway_to_client']['p99_ms']):>5} | {fmt(l['total']['p50_ms']):>19} "
              f"{fmt(l['total']['p99_ms']):>5}                    | {dp['one_way_p50_us'] / 1e3:>19.3f} "
              f"{dp['one_way_p99_us'] / 1e3:>5.3f} ({dp['size_bytes']} B)")
    if len(args) > 5:
        b = load(args[5])
        print(f"   in headless Chromium (latency-chromium.mjs, one page, {b['seconds']} s; page clock - gateway "
              f"clock {fmt(b['clock_offset_p50_ms'], 3)} ms):")
        for kind in ("scan", "pose"):
            t, g = b[kind]["publish_to_browser"], b[kind]["gateway_to_browser"]
            print(f"     {kind:<7} {t['count']:6d} | publish->browser p50 {fmt(t['p50_ms'])} p99 {fmt(t['p99_ms'])} "
                  f"(target p50 <= 20) | gateway->browser p50 {fmt(g['p50_ms'])} p99 {fmt(g['p99_ms'])}")
    cpu_lines(zero, three)
    scan_sizes(three)


def live(args):
    for i in range(0, len(args), 4):
        lidar, zero, three = args[i], load(args[i + 1]), load(args[i + 2])
        rigs = []
        if os.path.exists(args[i + 3]) and os.path.getsize(args[i + 3]):
            with open(args[i + 3]) as f:
                rigs = json.load(f)
        print(f" -- {lidar}")
        if rigs:
            r = rigs[0]
            print(f"   rig: LIO {r['lio_status']}, model {r['model']['tiles']} tiles / {r['model']['voxels']} voxels "
                  f"at the end; daemon CPU {r['cpu_percent']:.0f} %")
        cpu_lines(zero, three)
        bandwidth_table(three)
        scan_sizes(three)
        l = three["latency"]["scan"]
        dds = l["dds_to_gateway"]["p50_ms"]
        dds = "n/a (replayed: source times are the recording's)" if dds is None or dds > 3.6e6 else f"{dds:.2f} ms"
        print(f"   scan source_ns -> gateway p50 {dds} (the daemon's source time is the scan's stamp, up to a "
              f"scan before its write), gateway->client p50 {fmt(l['gateway_to_client']['p50_ms'])} "
              f"p99 {fmt(l['gateway_to_client']['p99_ms'])} ms")


def age(join):
    a = join.get("scan_age_meanwhile")
    return f" ({fmt(a['p50_ms'], 0)} / {fmt(a['max_ms'], 0)})" if a and a["count"] else ""


def latejoin(args):
    model = load(args[0])
    print(f"   model: {model['voxels']} voxels in {model['tiles']} tiles, {model['tile_bytes'] / 1e6:.2f} MB "
          f"({model['bytes_per_voxel']:.2f} B/voxel, light tiles as the daemon sends them live)")
    if os.path.exists(args[1]):
        with open(args[1]) as f:
            m = re.search(r"counter packets (\d+)", f.read())
        if m:
            print(f"   nftables dropped {m.group(1)} packets on the client's input in all")
    print("     link                              join | open ms | model end s (target) | tiles  MB    Mbit/s | "
          "scans meanwhile: their gateway -> client p50 / max ms")
    for i in range(2, len(args), 2):
        label, joins = args[i], load(args[i + 1])["joins"]
        target = "<= 3" if label == "loopback" else "<= 15"
        for n, j in enumerate(joins):
            end = j["model_end_ms"]
            rate = mbit(j["tile_bytes"], (end - j["model_begin_ms"]) / 1e3) if end else None
            print(f"     {label:<34} {n:>4} | {fmt(j['open_ms'], 0):>7} | "
                  f"{(fmt(end / 1e3, 2) if end else 'timed out'):>11} ({target:>5}) | {j['tiles']:>5} "
                  f"{j['tile_bytes'] / 1e6:5.2f} {fmt(rate, 1):>6} | {j['scans_meanwhile']}{age(j)}")


def chromium(args):
    print("   in headless Chromium (the web app as built; latejoin-chromium.mjs), s from the page's navigation:")
    print("     link                              join | model begins | last tile in | all decoded | drawn (target)")
    for i in range(0, len(args), 2):
        label, result = args[i], load(args[i + 1])
        target = "<= 3" if label == "loopback" else "<= 15"
        for n, j in enumerate(result["joins"]):
            print(f"     {label:<34} {n:>4} | {j['page_model_begin_s']:12.2f} | {j['page_last_tile_s']:12.2f} | "
                  f"{j['page_decoded_s']:11.2f} | {j['page_drawn_s']:5.2f} ({target})")


if __name__ == "__main__":
    {"latency": latency, "live": live, "latejoin": latejoin, "chromium": chromium}[sys.argv[1]](sys.argv[2:])
