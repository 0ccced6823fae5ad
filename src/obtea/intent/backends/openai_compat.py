"""Backends that speak the OpenAI HTTP API: OpenAI itself, vLLM, Ollama, llama.cpp servers.

Two endpoints are supported: chat (``/v1/chat/completions``) for instruction-tuned models, and
plain completions (``/v1/completions``) for base models, which get the conversation rendered as
text exactly as the embedded backend renders it (:mod:`.rendering`).

Grammar-constrained decoding is not part of the OpenAI API; servers take the grammar in an extra
body field, chosen with ``grammar_field``:

* ``"grammar"``: ``{"grammar": GBNF}`` (llama.cpp ``llama-server``, ``llama_cpp.server``);
* ``"structured_outputs"``: ``{"structured_outputs": {"grammar": GBNF}}`` (vLLM >= 0.12);
* ``"guided_grammar"``: ``{"guided_grammar": GBNF}`` (vLLM before 0.12);
* ``"none"``: the grammar is not sent (OpenAI itself, Ollama).

Options left out are read from the environment where set: ``OPENAI_BASE_URL``,
``OBTEA_OPENAI_MODEL``, ``OBTEA_OPENAI_API`` and ``OBTEA_GRAMMAR_FIELD``; the key comes from the
variable named by ``api_key_env`` (``OPENAI_API_KEY``), and local servers get a dummy key.

Requests use temperature 0 (unless told otherwise) and a fixed seed, and are retried with
exponential back-off on connection errors, rate limits and server errors; ``timeout`` bounds the
whole of one answer, retries and back-off included, also against a server that sends its
answer a byte at a time or stops after the headers (in the main thread an interval timer
interrupts the wait at the deadline; elsewhere each read is bounded). Responses are not
trusted: the body is read up to :data:`MAX_BODY_BYTES`, must be the JSON of the API
(``choices[0].message.content`` or ``choices[0].text`` a string; anything else, ``null``
included, is a "malformed response" error), and the answer is cut at
:data:`~.base.MAX_ANSWER_CHARS`.
"""

from __future__ import annotations

import json
import logging
import os
import time
from urllib.parse import urlsplit

from ...errors import BackendError, abbreviate
from ...processes import deadline_alarm
from .base import Message, cap_answer, check_messages, first_line
from .rendering import DEFAULT_CUE, completion_prompt

log = logging.getLogger(__name__)

GRAMMAR_FIELDS = ("grammar", "structured_outputs", "guided_grammar", "none")
APIS = ("chat", "completions")
DEFAULT_MODEL = "gpt-4o-mini"
DEFAULT_KEY_ENV = "OPENAI_API_KEY"
LOCAL_DUMMY_KEY = "sk-no-key-required"
#: Seconds one answer may take, retries included (and the most ``timeout`` may be: a day).
DEFAULT_TIMEOUT = 30.0
MAX_TIMEOUT = 86_400.0
#: Largest response body read; a longer one is refused (a goal answer is a few hundred bytes).
MAX_BODY_BYTES = 1_000_000


def grammar_body(grammar: str | None, field: str) -> dict:
    """The extra request body that carries ``grammar`` for a server of kind ``field``."""
    if grammar is None or field == "none":
        return {}
    if field == "grammar":
        return {"grammar": grammar}
    if field == "structured_outputs":
        return {"structured_outputs": {"grammar": grammar}}
    if field == "guided_grammar":
        return {"guided_grammar": grammar}
    raise BackendError(f"unknown grammar_field {field!r}; expected one of {', '.join(GRAMMAR_FIELDS)}")


class OpenAIBackend:
    """A model behind an OpenAI-compatible HTTP server."""

    def __init__(
        self,
        model: str | None = None,
        base_url: str | None = None,
        api_key_env: str = DEFAULT_KEY_ENV,
        api: str | None = None,
        grammar_field: str | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        max_retries: int = 3,
        backoff: float = 1.0,
        temperature: float = 0.0,
        seed: int = 0,
        max_tokens: int = 96,
        cue: str = DEFAULT_CUE,
    ):
        try:
            import openai
        except ImportError:
            raise BackendError("the openai backend needs the openai package; run ./install.sh") from None
        base_url = base_url or os.environ.get("OPENAI_BASE_URL") or None
        model = model or os.environ.get("OBTEA_OPENAI_MODEL") or None
        api = api or os.environ.get("OBTEA_OPENAI_API") or "chat"
        grammar_field = grammar_field or os.environ.get("OBTEA_GRAMMAR_FIELD") or None
        if api not in APIS:
            raise BackendError(f"unknown api {api!r}; expected one of {', '.join(APIS)}")
        if grammar_field is None:  # OpenAI itself rejects unknown fields; local servers take GBNF
            grammar_field = "none" if base_url is None else "grammar"
        if grammar_field not in GRAMMAR_FIELDS:
            raise BackendError(
                f"unknown grammar_field {grammar_field!r}; expected one of {', '.join(GRAMMAR_FIELDS)}"
            )
        if not 0 < timeout <= MAX_TIMEOUT:
            raise BackendError(f"the timeout must be more than 0 seconds and at most {MAX_TIMEOUT:,.0f}, "
                               f"not {timeout:g}")
        if base_url is not None:
            check_base_url(base_url)
        key = os.environ.get(api_key_env)
        if not key:
            if base_url is None:
                raise BackendError(
                    f"the openai backend needs an API key in the environment variable {api_key_env} "
                    "(or a base_url for a local server)"
                )
            key = LOCAL_DUMMY_KEY  # local servers ignore the key but the client requires one
        self._openai = openai
        self.model = model or DEFAULT_MODEL
        self.base_url = base_url
        self.url = base_url or "https://api.openai.com/v1"
        self.api = api
        self.grammar_field = grammar_field
        self.timeout = timeout
        self.max_retries = max_retries
        self.backoff = backoff
        self.temperature = temperature
        self.seed = seed
        self.max_tokens = max_tokens
        self.cue = cue
        self.name = f"openai:{self.model}"
        try:
            self._client = openai.OpenAI(base_url=base_url, api_key=key, timeout=timeout, max_retries=0)
        except ValueError as err:  # what the URL parser of the client refuses beyond check_base_url
            raise BackendError(f"the server URL {abbreviate(str(base_url))!r} is not valid: {err}") from None
        self._warned_grammar = False

    def _request(self, messages: list[Message], grammar: str | None, deadline: float) -> str:
        """One request, answered before ``deadline`` (a monotonic time) or a timeout error."""
        common = {
            "model": self.model,
            "temperature": self.temperature,
            "seed": self.seed,
            "max_tokens": self.max_tokens,
            "stop": ["\n"],
            "extra_body": grammar_body(grammar, self.grammar_field) or None,
        }
        client = self._client.with_options(timeout=max(0.001, deadline - time.monotonic()))
        if self.api == "chat":
            call, common["messages"] = client.chat.completions.with_streaming_response.create, messages
        else:
            call = client.completions.with_streaming_response.create
            common["prompt"] = completion_prompt(messages, self.cue)
        with call(**common) as response:
            body = self._read_body(response, deadline)
        return answer_text(body, self.api, self.url)

    def _read_body(self, response, deadline: float) -> bytes:
        """The body, read as it arrives (so the deadline is checked in a drip too); a read
        that times out is the deadline passing (each read may take the time left)."""
        chunks, size = [], 0
        try:
            for chunk in response.iter_bytes():
                size += len(chunk)
                if size > MAX_BODY_BYTES:
                    raise BackendError(f"malformed response from the server at {self.url}: "
                                       f"the body is larger than {MAX_BODY_BYTES:,} bytes")
                if time.monotonic() > deadline:
                    raise _DeadlinePassed()
                chunks.append(chunk)
        except BackendError:
            raise
        except Exception as err:  # the HTTP client's own (httpx or httpx2, by openai's version)
            if "Timeout" in type(err).__name__:
                raise _DeadlinePassed() from None
            raise BackendError(f"the server at {self.url} broke off its answer: "
                               f"{abbreviate(str(err) or type(err).__name__, 200)}") from None
        return b"".join(chunks)

    def complete(self, messages: list[Message], grammar: str | None = None) -> str:
        messages = check_messages(messages)
        if grammar is not None and self.grammar_field == "none" and not self._warned_grammar:
            log.warning("%s: grammar_field is 'none', answering without the grammar", self.name)
            self._warned_grammar = True
        errors = self._openai
        retryable = (errors.APIConnectionError, errors.RateLimitError, errors.InternalServerError)
        deadline = time.monotonic() + self.timeout
        attempt = 0
        while True:
            attempt += 1
            try:
                with deadline_alarm(deadline - time.monotonic(), _DeadlinePassed):
                    text = self._request(messages, grammar, deadline)
                log.debug("%s: %r", self.name, text[:200])
                return cap_answer(first_line(text), self.name)
            except _DeadlinePassed:
                raise BackendError(
                    f"no answer from the server at {self.url} within {self.timeout:g} s "
                    f"({attempt} attempt(s)): the answer had not arrived; see --timeout"
                ) from None
            except retryable as err:
                left = deadline - time.monotonic()
                if isinstance(err, errors.APITimeoutError) or left <= 0:
                    raise BackendError(
                        f"no answer from the server at {self.url} within {self.timeout:g} s "
                        f"({attempt} attempt(s)): {_reason(err)}; see --timeout"
                    ) from None
                if attempt > self.max_retries:
                    what = "cannot reach" if isinstance(err, errors.APIConnectionError) else "no answer from"
                    raise BackendError(
                        f"{what} the server at {self.url} after {attempt} attempt(s): {_reason(err)}"
                    ) from None
                delay = min(self.backoff * 2 ** (attempt - 1), left)
                log.info("%s: %s; retrying in %.1f s", self.url, _reason(err), delay)
                time.sleep(delay)
            except errors.APIStatusError as err:
                raise BackendError(
                    f"the server at {self.url} refused the request ({err.status_code}): {_reason(err)}"
                ) from None


def answer_text(body: bytes, api: str, url: str) -> str:
    """The answer in a response body of the chat or completions API; anything that is not
    that JSON shape is a :class:`BackendError` saying "malformed response" and what is wrong."""
    def malformed(what: str) -> BackendError:
        return BackendError(f"malformed response from the server at {url}: {what}")

    try:
        data = json.loads(body)
    except (ValueError, RecursionError):
        start = body[:200].decode("utf-8", errors="replace").strip().replace("\n", " ")
        kind = "an HTML page" if start.lower().startswith(("<!doctype html", "<html")) else "not JSON"
        raise malformed(f"{kind} ({abbreviate(start) or 'empty body'!r})") from None
    choices = data.get("choices") if isinstance(data, dict) else None
    if not isinstance(choices, list) or not choices:
        keys = ", ".join(sorted(map(str, data))[:5]) if isinstance(data, dict) else type(data).__name__
        raise malformed(f"no 'choices' list with an answer (found {abbreviate(keys) or 'nothing'})")
    choice = choices[0]
    if not isinstance(choice, dict):
        raise malformed("'choices[0]' is not an object")
    if api == "chat":
        message = choice.get("message")
        if not isinstance(message, dict):
            raise malformed("'choices[0]' has no 'message' object")
        content = message.get("content")
        if not isinstance(content, str):  # null too (a refusal, a tool call): no answer to read
            shown = "missing" if "content" not in message else "null" if content is None \
                else f"a {type(content).__name__}"
            raise malformed(f"'choices[0].message.content' is {shown}, not a string")
        return content
    text = choice.get("text")
    if not isinstance(text, str):
        raise malformed(f"'choices[0].text' is {'missing' if text is None else 'a ' + type(text).__name__}, "
                        "not a string")
    return text


def check_base_url(url: str) -> None:
    """Refuse a server URL that is not ``http(s)://host[:port][/path]`` (one clear line instead
    of the HTTP client's traceback at the first request)."""
    try:
        parts = urlsplit(url)
        parts.port  # noqa: B018 (parsing the port is the check)
    except ValueError as err:
        raise BackendError(f"the server URL {abbreviate(url)!r} is not valid: {err}") from None
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise BackendError(f"the server URL {abbreviate(url)!r} is not valid: expected "
                           "http://HOST[:PORT]/PATH or https://...")


class _DeadlinePassed(BaseException):
    """The deadline of one answer passed (a BaseException, so that the HTTP client's handlers
    of its own errors let it through when the alarm interrupts it)."""


def _reason(err: Exception) -> str:
    """A one-line reason from an openai exception (its message, or its cause's)."""
    text = str(err).strip() or type(err).__name__
    cause = err.__cause__
    if cause is not None and str(cause).strip() and text in ("Connection error.", "Request timed out."):
        text = f"{text.rstrip('.')} ({str(cause).strip()})"
    return abbreviate(text.splitlines()[0], 200)
