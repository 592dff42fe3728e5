// The engineer's application download (issue 11): the chosen .dplc file is POSTed to the gateway
// (/api/download), which forwards it over LCM to the runtime and answers with its verdict.
const $ = (id) => document.getElementById(id);

export function downloadRole(role, replay) {
  const eng = role === "engineer" && !replay;
  $("dl-file").disabled = !eng;
  $("dl-send").disabled = !eng;
}

export function setupDownload() {
  $("dl-send").onclick = async () => {
    const f = $("dl-file").files[0];
    const out = $("dl-reply");
    if (!f) {
      out.textContent = "choose a .dplc file first";
      out.className = "reply err";
      return;
    }
    $("dl-send").disabled = true;
    out.textContent = `sending ${f.name} (${f.size} bytes) ...`;
    out.className = "reply";
    try {
      const r = await fetch("/api/download", { method: "POST", body: f, headers: { "X-File-Name": f.name } });
      const m = await r.json();
      out.textContent = (m.accepted ? "accepted: " : "refused: ") + m.text;
      out.className = "reply " + (m.accepted ? "ok" : "err");
    } catch (e) {
      out.textContent = "refused: " + e;
      out.className = "reply err";
    }
    $("dl-send").disabled = false;
  };
}
