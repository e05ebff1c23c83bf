"""A tiny misbehaving chat server for the failure tests, run as its own process on 127.0.0.1.

``python tests/fake_llm_server.py MODE PORT_FILE``: binds a free port, writes it to PORT_FILE, serves until killed.
Every request is appended to ``PORT_FILE.requests`` (one JSON line: path and body) so a test can count them.

Modes (the failures a user meets; the real server is llama-cpp-python's, see tests/test_server_backend.py):

- ``badjson``: an OpenAI chat completion whose content is never valid JSON.
- ``slow``: an OpenAI chat completion that takes 60 s to start answering.
- ``ollama-flaky``: Ollama ``/api/chat``: HTTP 503 on the first request, then a valid JSON reply.
"""

from __future__ import annotations

import json
import sys
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

BAD_REPLY = 'Sure! Here is the JSON: {"mood": "sad", "reason": unquoted text'
GOOD_OLLAMA = '{"mood": "sad", "reason": "sarcasm about the exam"}'


def completion(content: str) -> dict:
    return {"id": "chatcmpl-fake", "object": "chat.completion", "created": int(time.time()), "model": "fake",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
            "usage": {"prompt_tokens": 10, "completion_tokens": 12, "total_tokens": 22}}


class Handler(BaseHTTPRequestHandler):
    mode = "badjson"
    log_path = Path("requests.jsonl")
    count = 0

    def log_message(self, *args) -> None:  # quiet
        pass

    def _send(self, status: int, body: dict) -> None:
        data = json.dumps(body).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def do_POST(self) -> None:  # noqa: N802 - http.server's name
        length = int(self.headers.get("Content-Length", 0))
        body = json.loads(self.rfile.read(length) or b"{}")
        Handler.count += 1
        with Handler.log_path.open("a", encoding="utf-8") as fh:
            fh.write(json.dumps({"path": self.path, "body": body}) + "\n")
        if self.mode == "badjson":
            self._send(200, completion(BAD_REPLY))
        elif self.mode == "slow":
            time.sleep(60)
            self._send(200, completion(GOOD_OLLAMA))
        elif self.mode == "ollama-flaky":
            if Handler.count == 1:
                self._send(503, {"error": "model is loading, try again"})
            else:
                self._send(200, {"model": body.get("model", "fake"), "created_at": "2026-01-01T00:00:00Z",
                                 "message": {"role": "assistant", "content": GOOD_OLLAMA}, "done": True,
                                 "done_reason": "stop", "prompt_eval_count": 10, "eval_count": 12})
        else:
            self._send(400, {"error": f"unknown mode {self.mode}"})


def main() -> None:
    mode, port_file = sys.argv[1], Path(sys.argv[2])
    Handler.mode = mode
    Handler.log_path = port_file.with_suffix(".requests")
    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    port_file.write_text(str(server.server_address[1]))
    server.serve_forever()


if __name__ == "__main__":
    main()
