"""`deltaplc hmi …`: the web HMI's gateway and its user file.

  deltaplc hmi serve [--lcm URL] [--bind 127.0.0.1] [--port 8080] [--users FILE] [--audit FILE] ...
  deltaplc hmi adduser NAME --role viewer|operator|engineer [--users FILE] [--password-stdin]
  deltaplc hmi deluser NAME [--users FILE]
"""
import argparse
import getpass
import os
import sys

from . import users as userdb

DEFAULT_USERS = os.path.join(os.path.expanduser("~"), ".config", "deltaplc", "hmi-users.json")
DEFAULT_AUDIT = os.path.join(os.path.expanduser("~"), ".local", "state", "deltaplc", "hmi-audit.jsonl")


def main(argv=None):
    p = argparse.ArgumentParser(prog="deltaplc hmi", description="web HMI of deltaplc (gateway LCM <-> browser)")
    sub = p.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("serve", help="run the gateway and serve the page")
    s.add_argument("--lcm", default="default", help="LCM provider URL (default: $LCM_DEFAULT_URL or LCM's default)")
    s.add_argument("--bind", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    s.add_argument("--port", type=int, default=8080)
    s.add_argument("--users", default=os.environ.get("DELTAPLC_HMI_USERS", DEFAULT_USERS))
    s.add_argument("--audit", default=os.environ.get("DELTAPLC_HMI_AUDIT", DEFAULT_AUDIT), help="audit log (JSON lines)")
    s.add_argument("--web", default=os.environ.get("DELTAPLC_HMI_WEB", ""), help="the built front end (build/host_ui/web)")
    s.add_argument("--rate", type=float, default=60.0, help="updates per second to each browser, 30..60 (default 60)")
    s.add_argument("--browser-timeout", type=float, default=1.5,
                   help="stop the runtime heartbeat of a page not heard for this long, s (default 1.5)")
    s.add_argument("--login-failures", type=int, default=5,
                   help="failed logins in a row (per user and per address) from which on each failure locks "
                        "logins for 1 s, doubling up to 5 min (default 5, 1..100)")
    s.add_argument("--replay", action="store_true", help="the LCM traffic is a replay (lcm-logplayer): commands off")
    s.add_argument("--tls-cert")
    s.add_argument("--tls-key")
    a = sub.add_parser("adduser", help="add or replace a user")
    a.add_argument("name")
    a.add_argument("--role", required=True, choices=userdb.ROLES)
    a.add_argument("--users", default=os.environ.get("DELTAPLC_HMI_USERS", DEFAULT_USERS))
    a.add_argument("--password-stdin", action="store_true", help="read the password from stdin (one line)")
    d = sub.add_parser("deluser", help="remove a user")
    d.add_argument("name")
    d.add_argument("--users", default=os.environ.get("DELTAPLC_HMI_USERS", DEFAULT_USERS))
    args = p.parse_args(argv)

    if args.cmd == "serve":
        if not 30 <= args.rate <= 60:
            p.error("--rate must be in 30..60")
        if not 0.2 <= args.browser_timeout <= 30:
            p.error("--browser-timeout must be in 0.2..30 s")
        if not 1 <= args.login_failures <= 100:
            p.error("--login-failures must be in 1..100")
        if not 1 <= args.port <= 65535:
            p.error("--port must be in 1..65535")
        if bool(args.tls_cert) != bool(args.tls_key):
            p.error("--tls-cert and --tls-key go together")
        if not args.web:
            p.error("--web DIR (the built front end) is required")
        from . import server
        server.serve(args)
        return 0
    if args.cmd == "adduser":
        if args.password_stdin:
            pw = sys.stdin.readline().rstrip("\n")
        else:
            pw = getpass.getpass(f"password for {args.name}: ")
            if getpass.getpass("again: ") != pw:
                print("deltaplc hmi: the passwords differ", file=sys.stderr)
                return 2
        try:
            userdb.add_user(args.users, args.name, args.role, pw)
        except ValueError as e:
            print(f"deltaplc hmi: {e}", file=sys.stderr)
            return 2
        print(f"deltaplc hmi: {args.name} ({args.role}) in {args.users}")
        return 0
    if args.cmd == "deluser":
        if not userdb.remove_user(args.users, args.name):
            print(f"deltaplc hmi: no user '{args.name}' in {args.users}", file=sys.stderr)
            return 1
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main())
