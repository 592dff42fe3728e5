"""The engineer's application download (issue 11): POST /api/download with the .dplc file as the
body (header X-File-Name), forwarded over LCM (download.py: chunks, ACKs, SHA-256) to the runtime
(`deltaplc-runtime --app-file … --lcm URL --lcm-download`), whose verdict comes back as JSON
{"accepted", "text"}. Only for the engineer role (viewer and operator: 403, audited), only from
this server's own page (Origin, as for the WebSocket), at most 64 MiB; replay mode sends nothing."""
import asyncio
import os

from aiohttp import web

from . import download as dl

MAX_FILE = 64 << 20


def add_routes(gw, app):
    async def api_download(request):
        sess = gw.session(request)
        if not sess:
            raise web.HTTPUnauthorized(text="log in first")
        if not gw.origin_ok(request):
            gw.stats["download_bad_origin"] += 1
            raise web.HTTPForbidden(text="Origin is not this server")
        user, role = sess
        name = os.path.basename(request.headers.get("X-File-Name", "") or "upload.dplc")[:200]
        rec = {"user": user, "role": role, "command": "download", "params": {"file": name}}
        if role != "engineer" or gw.replay:
            gw.stats["refused_role"] += 1
            rec.update(result="rejected", error="Forbidden")
            gw.audit(rec)
            text = "replay: commands are off" if gw.replay else f"role '{role}' may not download programs (engineer)"
            return web.json_response({"accepted": False, "text": text}, status=403)
        data = bytearray()
        while True:
            chunk = await request.content.read(65536)
            if not chunk:
                break
            data += chunk
            if len(data) > MAX_FILE:
                return web.json_response({"accepted": False, "text": "file larger than 64 MiB"}, status=413)
        if not data:
            return web.json_response({"accepted": False, "text": "empty file"}, status=400)
        loop = asyncio.get_running_loop()
        try:
            ok, text = await loop.run_in_executor(
                None, lambda: dl.send(bytes(data), name, url=gw.url, host=gw.gw_host + "-download", user=user))
        except dl.NoAnswer as e:
            ok, text = False, f"no answer from a runtime ({e}); is it run with --app-file --lcm --lcm-download?"
        gw.stats["downloads_accepted" if ok else "downloads_refused"] += 1
        rec.update(result="accepted" if ok else "rejected", text=text, bytes=len(data))
        gw.audit(rec)
        return web.json_response({"accepted": ok, "text": text})

    app.router.add_post("/api/download", api_download)
