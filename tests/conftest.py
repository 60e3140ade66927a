import os
import sys

sys.path.insert(0, os.path.dirname(__file__))  # tests/helpers.py


def pytest_collection_modifyitems(items):
    # The C++ builds first (the sanitizer build is most of the suite's time): under
    # pytest-xdist's work stealing they then run on one worker beside the Python tests on the
    # other, not after them. sort is stable: each file keeps its order.
    items.sort(key=lambda item: item.path.name != "test_cpp.py")
