"""Users and roles of the HMI: a JSON file of scrypt hashes (hashlib.scrypt, n=2**14, r=8, p=1).

Roles: viewer (sees), operator (commands the robot), engineer (also writes and forces variables)."""
import hashlib
import hmac
import json
import os
import secrets

ROLES = ("viewer", "operator", "engineer")
_N, _R, _P = 2 ** 14, 8, 1


def hash_password(password: str) -> str:
    salt = secrets.token_bytes(16)
    dk = hashlib.scrypt(password.encode(), salt=salt, n=_N, r=_R, p=_P, dklen=32)
    return f"scrypt${_N}${_R}${_P}${salt.hex()}${dk.hex()}"


def verify_password(password: str, stored: str) -> bool:
    try:
        algo, n, r, p, salt, dk = stored.split("$")
        if algo != "scrypt":
            return False
        got = hashlib.scrypt(password.encode(), salt=bytes.fromhex(salt), n=int(n), r=int(r), p=int(p),
                             dklen=len(bytes.fromhex(dk)))
        return hmac.compare_digest(got, bytes.fromhex(dk))
    except (ValueError, TypeError):
        return False


def load(path: str) -> dict:
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    return data.get("users", {})


def save(path: str, users: dict) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        json.dump({"users": users}, f, indent=1, sort_keys=True)
    os.replace(tmp, path)


def add_user(path: str, name: str, role: str, password: str) -> None:
    if role not in ROLES:
        raise ValueError(f"role must be one of {', '.join(ROLES)}, not '{role}'")
    if not name or len(name) > 64 or not all(c.isalnum() or c in "-_." for c in name):
        raise ValueError("user names are 1..64 characters of letters, digits, '-', '_', '.'")
    if len(password) < 8:
        raise ValueError("the password needs at least 8 characters")
    users = load(path)
    users[name] = {"role": role, "hash": hash_password(password)}
    save(path, users)


def remove_user(path: str, name: str) -> bool:
    users = load(path)
    if name not in users:
        return False
    del users[name]
    save(path, users)
    return True


def authenticate(users: dict, name: str, password: str):
    """The user's role, or None."""
    u = users.get(name)
    if u is None:
        verify_password(password, hash_password("x" * 8))  # same time for unknown users
        return None
    return u["role"] if verify_password(password, u["hash"]) else None
