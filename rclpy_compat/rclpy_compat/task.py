"""A minimal Future (rclpy/task.py) for spin_until_future_complete."""
import threading


class Future:

    def __init__(self, *, executor=None):
        self._lock = threading.Lock()
        self._done = False
        self._cancelled = False
        self._result = None
        self._exception = None
        self._callbacks = []
        self._executor = executor

    def cancel(self):
        with self._lock:
            if not self._done:
                self._cancelled = True
        self._schedule_or_invoke_done_callbacks()

    def cancelled(self):
        return self._cancelled

    def done(self):
        return self._done or self._cancelled

    def result(self):
        if self._exception:
            raise self._exception
        return self._result

    def exception(self):
        return self._exception

    def set_result(self, result):
        with self._lock:
            self._result = result
            self._done = True
        self._schedule_or_invoke_done_callbacks()

    def set_exception(self, exception):
        with self._lock:
            self._exception = exception
            self._done = True
        self._schedule_or_invoke_done_callbacks()

    def add_done_callback(self, callback):
        invoke = False
        with self._lock:
            if self._done or self._cancelled:
                invoke = True
            else:
                self._callbacks.append(callback)
        if invoke:
            callback(self)

    def _set_executor(self, executor):
        self._executor = executor

    def _schedule_or_invoke_done_callbacks(self):
        callbacks, self._callbacks = self._callbacks, []
        for callback in callbacks:
            callback(self)
        if self._executor is not None:
            self._executor.wake()
