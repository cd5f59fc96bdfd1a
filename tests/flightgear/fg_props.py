#!/usr/bin/env python3
"""Reads FlightGear properties over its telnet property server (fgfs --telnet=PORT), stdlib only.

    fg_props.py PORT --wait SECONDS PROP...   waits until the server answers and /sim/fdm-initialized and
                                             /sim/sceneryloaded are true, then prints "PROP VALUE" per PROP
Exit 1 when the server does not answer in time.
"""
import socket
import sys
import time


def session(port, timeout):
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.settimeout(timeout)
    return s, s.makefile("rw", newline="\r\n")


def get(f, prop):
    """The value of `prop`: FlightGear answers "/path = 'value' (type)"."""
    f.write("get " + prop + "\r\n")
    f.flush()
    line = f.readline().strip()
    first, last = line.find("'"), line.rfind("'")
    return line[first + 1:last] if 0 <= first < last else ""


def main():
    port = int(sys.argv[1])
    deadline = time.time() + float(sys.argv[3])
    props = sys.argv[4:]
    while time.time() < deadline:
        try:
            s, f = session(port, 60)
            if get(f, "/sim/fdm-initialized") == "true" and get(f, "/sim/sceneryloaded") == "true":
                for p in props:
                    print(p, get(f, p))
                return 0
            s.close()
        except OSError:
            pass
        time.sleep(2)
    print("FlightGear's property server did not answer with an initialized FDM and loaded scenery in time", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
