//! [`CoupledSystem`]: slaves, connections and the output cache.
//!
//! Every output that feeds a connection or is recorded (a "probe") gets one slot in a value
//! cache; [`CoupledSystem::refresh`] reads a slave's slots with one `get` call and rejects
//! non-finite values, [`CoupledSystem::apply_inputs`] writes a slave's inputs with one `set`.

use crate::fmi::FmuError;

use super::slave::Slave;

/// A variable of one slave.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    /// Index of the slave in the system.
    pub slave: usize,
    /// Value reference.
    pub reference: u32,
    /// Variable name (for errors and column headers).
    pub name: String,
}

/// The physical quantity a connection carries; decides tolerances and the iterative master's hold rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A force, N (held at the step mean by the iterative master).
    Force,
    /// A position, m (held at its start value).
    Position,
    /// A velocity, m/s; `position` is the connection index of the matching position, whose
    /// secant over the step the iterative master uses.
    Velocity {
        /// Connection index of the matching position.
        position: usize,
    },
}

/// Output `from` drives input `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Source output.
    pub from: Port,
    /// Target input.
    pub to: Port,
    /// What it carries.
    pub quantity: Quantity,
}

/// Errors while exchanging values.
#[derive(Debug, thiserror::Error)]
pub enum SystemError {
    /// The unit reported a failure.
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// An output is NaN or infinite.
    #[error("FMU {fmu}: output '{variable}' is {value} at t = {time} s")]
    NonFinite {
        /// Slave name.
        fmu: String,
        /// Variable name.
        variable: String,
        /// The value.
        value: f64,
        /// Communication point, s.
        time: f64,
    },
}

/// Slaves, connections and cached outputs.
pub struct CoupledSystem<S: Slave> {
    /// The units, in the order their indices refer to.
    pub slaves: Vec<S>,
    connections: Vec<Connection>,
    probes: Vec<Port>,
    /// Slot of each connection source.
    connection_slots: Vec<usize>,
    /// Slot of each probe.
    probe_slots: Vec<usize>,
    /// Per slave: references to read, their slots and names.
    reads: Vec<(Vec<u32>, Vec<usize>, Vec<String>)>,
    /// Per slave: (reference, connection index) of its inputs.
    inputs: Vec<Vec<(u32, usize)>>,
    values: Vec<f64>,
    read_scratch: Vec<f64>,
    /// Connection values at the previous communication point (for extrapolating holds).
    previous: Option<Vec<f64>>,
}

impl<S: Slave> CoupledSystem<S> {
    /// Builds the system. `probes` are extra outputs to keep current (recorded by the caller).
    pub fn new(slaves: Vec<S>, connections: Vec<Connection>, probes: Vec<Port>) -> Self {
        let mut reads: Vec<(Vec<u32>, Vec<usize>, Vec<String>)> =
            (0..slaves.len()).map(|_| Default::default()).collect();
        let slot_of = |port: &Port,
                       reads: &mut Vec<(Vec<u32>, Vec<usize>, Vec<String>)>,
                       next: &mut usize| {
            let entry = &mut reads[port.slave];
            if let Some(i) = entry.0.iter().position(|&r| r == port.reference) {
                return entry.1[i];
            }
            entry.0.push(port.reference);
            entry.1.push(*next);
            entry.2.push(port.name.clone());
            *next += 1;
            *next - 1
        };
        let mut next = 0;
        let connection_slots = connections
            .iter()
            .map(|c| slot_of(&c.from, &mut reads, &mut next))
            .collect();
        let probe_slots = probes
            .iter()
            .map(|p| slot_of(p, &mut reads, &mut next))
            .collect();
        let mut inputs = vec![Vec::new(); slaves.len()];
        for (index, connection) in connections.iter().enumerate() {
            inputs[connection.to.slave].push((connection.to.reference, index));
        }
        let widest = reads.iter().map(|r| r.0.len()).max().unwrap_or(0);
        Self {
            slaves,
            connections,
            probes,
            connection_slots,
            probe_slots,
            reads,
            inputs,
            values: vec![0.0; next],
            read_scratch: vec![0.0; widest],
            previous: None,
        }
    }

    /// Takes the connection values a master stored at the previous communication point.
    pub fn take_previous_values(&mut self) -> Option<Vec<f64>> {
        self.previous.take()
    }

    /// Stores the connection values of this communication point for the next step.
    pub fn set_previous_values(&mut self, values: Vec<f64>) {
        self.previous = Some(values);
    }

    /// The connections.
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    /// The probes.
    pub fn probes(&self) -> &[Port] {
        &self.probes
    }

    /// Current value of each connection's source output.
    pub fn connection_values(&self) -> Vec<f64> {
        self.connection_slots
            .iter()
            .map(|&s| self.values[s])
            .collect()
    }

    /// Current value of connection `index`'s source.
    pub fn connection_value(&self, index: usize) -> f64 {
        self.values[self.connection_slots[index]]
    }

    /// Current value of probe `index`.
    pub fn probe_value(&self, index: usize) -> f64 {
        self.values[self.probe_slots[index]]
    }

    /// Reads the outputs of slave `slave` at communication point `time`.
    ///
    /// # Errors
    /// A slave's failure or a non-finite value.
    pub fn refresh(&mut self, slave: usize, time: f64) -> Result<(), SystemError> {
        let (references, slots, names) = &self.reads[slave];
        if references.is_empty() {
            return Ok(());
        }
        let scratch = &mut self.read_scratch[..references.len()];
        self.slaves[slave].get(references, scratch)?;
        for ((value, &slot), name) in scratch.iter().zip(slots).zip(names) {
            if !value.is_finite() {
                return Err(SystemError::NonFinite {
                    fmu: self.slaves[slave].name().to_string(),
                    variable: name.clone(),
                    value: *value,
                    time,
                });
            }
            self.values[slot] = *value;
        }
        Ok(())
    }

    /// Reads every slave's outputs.
    ///
    /// # Errors
    /// As [`CoupledSystem::refresh`].
    pub fn refresh_all(&mut self, time: f64) -> Result<(), SystemError> {
        (0..self.slaves.len()).try_for_each(|s| self.refresh(s, time))
    }

    /// Writes the inputs of `slave`: input of connection c gets `value(c)`.
    ///
    /// # Errors
    /// A slave's failure.
    pub fn apply_inputs(
        &mut self,
        slave: usize,
        value: impl Fn(usize) -> f64,
    ) -> Result<(), SystemError> {
        let inputs = &self.inputs[slave];
        if inputs.is_empty() {
            return Ok(());
        }
        let references: Vec<u32> = inputs.iter().map(|&(r, _)| r).collect();
        let values: Vec<f64> = inputs.iter().map(|&(_, c)| value(c)).collect();
        self.slaves[slave].set(&references, &values)?;
        Ok(())
    }

    /// Writes the inputs of `slave` from the current cached source values.
    ///
    /// # Errors
    /// A slave's failure.
    pub fn apply_current_inputs(&mut self, slave: usize) -> Result<(), SystemError> {
        let current = self.connection_values();
        self.apply_inputs(slave, |c| current[c])
    }
}
