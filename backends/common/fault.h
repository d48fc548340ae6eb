/* fault.h: simulated device faults, for the tests of the failure paths.
 * SLUICE_FAULT=launch:KERNEL:N makes the N-th launch of KERNEL (1 = the first) report a device
 * error as if the driver had returned it; unset, nothing ever fails. */
#ifndef SL_FAULT_H
#define SL_FAULT_H

/* 1 when this launch of kernel is the one to fail */
int sl_fault_launch(const char *kernel);
/* SLUICE_FAULT=device_memory:BYTES: the device memory a backend believes it has (else
 * `actual`), to test the too-big-for-the-device message */
double sl_fault_device_memory(double actual);

#define SL_FAULT_NOTE " (simulated by SLUICE_FAULT)"

#endif
