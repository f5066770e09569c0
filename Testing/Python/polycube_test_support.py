"""Shared set-up of the pvpython tests: arguments, plugin loading, small assertions."""
import argparse
import sys


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True, help="path of PolycubePlugin.so")
    parser.add_argument("--data", required=True, help="the project's Data folder")
    parser.add_argument("--output", required=True, help="folder for test outputs")
    return parser.parse_args()


def load_plugin(path, namespace):
    from paraview.simple import LoadPlugin
    LoadPlugin(path, remote=False, ns=namespace)


def check(condition, message):
    """Fails the test (non-zero exit, 'FAILED' in the log) when condition is false."""
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)
    print("ok: " + message)
