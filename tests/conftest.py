"""Root of the test tree. Being a conftest of the `tests` package, it puts the repository root on sys.path
(pytest's prepend import mode), so every test folder, package or not, can import `tests.environment`."""
