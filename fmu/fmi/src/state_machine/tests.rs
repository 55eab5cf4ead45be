use super::*;

#[test]
fn do_step_only_in_step_mode() {
    for state in [
        FmiState::Instantiated,
        FmiState::InitializationMode,
        FmiState::StepFailed,
        FmiState::Terminated,
        FmiState::Error,
        FmiState::Fatal,
    ] {
        assert!(!allowed(Call::DoStep, state), "{state:?}");
    }
    assert!(allowed(Call::DoStep, FmiState::StepMode));
}

#[test]
fn fatal_allows_nothing() {
    for call in [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::GetValues,
        Call::SetValues,
        Call::DoStep,
        Call::Terminate,
        Call::Reset,
        Call::ReadFmuState,
        Call::WriteFmuState,
        Call::GetStatus,
    ] {
        assert!(!allowed(call, FmiState::Fatal), "{call:?}");
    }
}

#[test]
fn no_get_before_initialization() {
    assert!(!allowed(Call::GetValues, FmiState::Instantiated));
    assert!(allowed(Call::SetValues, FmiState::Instantiated));
    assert!(!allowed(Call::SetValues, FmiState::Terminated));
}
