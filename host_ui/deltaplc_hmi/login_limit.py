"""Login rate limit of the HMI gateway: exponential back-off per user name and per source address.

From the `failures`-th failed login in a row for a key (a user name, or an address) on, each failure
locks that key for base_s * 2**k seconds, k the failures past that one, at most max_s.
A login while a key is locked is refused without looking at the password (no scrypt work for a
guesser either) and does not lengthen the lock. A successful login clears its user name's record;
an address's record is forgotten forget_s after its last failure (a success does not clear it: one
valid account must not reset the guesses made from that address at the others). At most max_keys
records are kept (the oldest go first): a flood of invented names cannot grow the table."""
import collections
import time


class LoginLimiter:
    def __init__(self, failures=5, base_s=1.0, max_s=300.0, forget_s=900.0, max_keys=10000, clock=time.monotonic):
        if failures < 1 or base_s <= 0 or max_s < base_s:
            raise ValueError("login limit: failures >= 1 and 0 < base_s <= max_s")
        self.failures, self.base_s, self.max_s, self.forget_s = failures, base_s, max_s, forget_s
        self.max_keys, self.clock = max_keys, clock
        self._keys = collections.OrderedDict()  # key -> [failures in a row, locked until, last failure]

    def _get(self, key, now):
        rec = self._keys.get(key)
        if rec is not None and now - rec[2] > self.forget_s and now >= rec[1]:
            del self._keys[key]
            return None
        return rec

    def retry_after(self, user, address):
        """Seconds until a login for user from address may be tried (0: it may now)."""
        now = self.clock()
        wait = 0.0
        for key in (("user", user), ("addr", address)):
            rec = self._get(key, now)
            if rec is not None:
                wait = max(wait, rec[1] - now)
        return wait

    def failed(self, user, address):
        now = self.clock()
        for key in (("user", user), ("addr", address)):
            rec = self._get(key, now) or [0, 0.0, now]
            rec[0] += 1
            rec[2] = now
            past = rec[0] - self.failures
            if past >= 0:
                rec[1] = now + min(self.max_s, self.base_s * 2 ** min(past, 62))
            self._keys[key] = rec
            self._keys.move_to_end(key)
        while len(self._keys) > self.max_keys:
            self._keys.popitem(last=False)

    def succeeded(self, user):
        self._keys.pop(("user", user), None)
