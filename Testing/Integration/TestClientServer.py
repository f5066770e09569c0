"""Client-server: starts pvserver on a free localhost port, connects this pvpython to it, loads
the plugin on the server and runs labeling + corner classifier there on fandisk.

The server is always stopped at the end (terminate, then kill), also when a check fails.
"""
import argparse
import os
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from polycube_test_support import check  # noqa: E402

START_TIMEOUT = 60.0  # seconds for pvserver to start listening


def free_port():
    """A TCP port on localhost that nothing listens on now (the OS picks it)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(pvserver, port, log_path):
    """Starts pvserver and waits, bounded, until it reports that it accepts connections."""
    log = open(log_path, "w")
    server = subprocess.Popen([pvserver, "--server-port=%d" % port, "--force-offscreen-rendering", "--timeout=5"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ready = threading.Event()

    def pump():
        for line in server.stdout:
            log.write(line)
            log.flush()
            if "Accepting connection" in line:
                ready.set()
        log.close()

    threading.Thread(target=pump, daemon=True).start()
    deadline = time.time() + START_TIMEOUT
    while not ready.is_set() and server.poll() is None and time.time() < deadline:
        ready.wait(0.2)
    return server, ready.is_set()


def stop_server(server):
    # pvserver may exit by itself once the client has disconnected; else it is terminated.
    try:
        server.wait(2)
    except subprocess.TimeoutExpired:
        pass
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(10)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(10)


def run_checks(args, port):
    from paraview import servermanager
    from paraview.simple import Connect, Disconnect, LoadPlugin, OpenDataFile

    # The loopback address, not the name: minimal systems and containers may have no /etc/hosts.
    connection = Connect("127.0.0.1", port)
    check(connection is not None and servermanager.ActiveConnection.IsRemote(), "connected to pvserver on port %d" % port)
    # The plugin is REQUIRED_ON_SERVER: loading it remotely makes the server create the filters.
    LoadPlugin(args.plugin, remote=True, ns=globals())
    check("PolycubeInitialLabeling" in globals() and "PolycubeCornerClassifier" in globals(),
          "remote plugin load defines the Polycube proxies")

    reader = OpenDataFile(os.path.join(args.data, "fandisk.obj"))
    labeling = PolycubeInitialLabeling(Input=reader)  # noqa: F821 -- defined by LoadPlugin
    classifier = PolycubeCornerClassifier(Input=labeling)  # noqa: F821
    classifier.UpdatePipeline()

    # Data information comes from the server without moving the data.
    info = classifier.GetDataInformation(0)
    check(info.GetNumberOfCells() == 12946, "server-side surface has 12946 cells")
    check(classifier.CellData["PolycubeLabel"] is not None and classifier.CellData["ChartId"] is not None,
          "server reports PolycubeLabel and ChartId cell arrays")

    surface = servermanager.Fetch(classifier, idx=0)
    labels = surface.GetCellData().GetArray("PolycubeLabel")
    check(labels is not None and labels.GetNumberOfTuples() == 12946 and labels.GetRange() == (0.0, 5.0),
          "fetched labels: 12946 values in 0..5")
    fields = surface.GetFieldData()
    loops = servermanager.Fetch(classifier, idx=1)
    corners = servermanager.Fetch(classifier, idx=2)
    check(loops.GetNumberOfCells() == fields.GetArray("NumberOfLoops").GetValue(0) > 0,
          "fetched %d boundary loops" % loops.GetNumberOfCells())
    check(corners.GetNumberOfPoints() == fields.GetArray("NumberOfCorners").GetValue(0) > 0,
          "fetched %d corners" % corners.GetNumberOfPoints())
    types = corners.GetPointData().GetArray("CornerType")
    counts = {}
    for i in range(types.GetNumberOfTuples()):
        counts[int(types.GetValue(i))] = counts.get(int(types.GetValue(i)), 0) + 1
    for valence in (3, 5, 6):
        expected = fields.GetArray("nV%d" % valence).GetValue(0)
        check(counts.get(valence, 0) == expected, "corners output has nV%d = %d corners of type %d"
              % (valence, expected, valence))
    Disconnect()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--pvserver", required=True)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--output", required=True)
    args = parser.parse_args()

    port = free_port()
    server, listening = start_server(args.pvserver, port, os.path.join(args.output, "pvserver.log"))
    try:
        check(listening, "pvserver listens on port %d within %d s" % (port, START_TIMEOUT))
        run_checks(args, port)
    finally:
        stop_server(server)
    print("all checks passed")


if __name__ == "__main__":
    main()
