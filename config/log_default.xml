<?xml version="1.0" encoding="UTF-8"?>
<!-- Log file for logger_node (its log option, see logger_node help): the default files, written out (same as no option).
     Each <file> gets one row per sample of its topic: column 1 is sim_time_s, then the <column>s in order.
     Topics: VehicleState, PilotControls, SimStatus; an unknown column name makes logger_node list the valid ones. -->
<log>
  <file name="pilot_ctrls.csv" topic="PilotControls">
    <column name="collective"/>
    <column name="lateral_cyclic"/>
    <column name="longitudinal_cyclic"/>
    <column name="pedal"/>
  </file>
  <file name="states.csv" topic="VehicleState">
    <column name="u_mps"/>  <column name="v_mps"/>  <column name="w_mps"/>
    <column name="p_radps"/> <column name="q_radps"/> <column name="r_radps"/>
    <column name="phi_rad"/> <column name="theta_rad"/> <column name="psi_rad"/>
    <column name="x_n_m"/>  <column name="y_e_m"/>  <column name="z_d_m"/>
    <column name="beta_0_rad"/> <column name="beta_1c_rad"/> <column name="beta_1s_rad"/>
    <column name="lambda_0"/> <column name="lambda_1c"/> <column name="lambda_1s"/> <column name="lambda_0_tail"/>
    <column name="power_w"/> <column name="airspeed_mps"/> <column name="altitude_m"/> <column name="height_agl_m"/>
  </file>
  <file name="sim_status.csv" topic="SimStatus">
    <column name="vehicle_id"/> <column name="state"/> <column name="last_request_id"/> <column name="frame"/>
    <column name="overruns"/> <column name="skipped_sim_time_s"/> <column name="compute_p50_s"/> <column name="compute_p99_s"/>
    <column name="compute_max_s"/> <column name="wake_p50_s"/> <column name="wake_p99_s"/> <column name="wake_max_s"/>
    <column name="pilot_alive"/> <column name="controlling_source_id"/> <column name="inputs.rejected_pilot_controls"/> <column name="inputs.rejected_trim_commands"/>
    <column name="inputs.rejected_sim_controls"/> <column name="inputs.coalesced_trim_commands"/> <column name="inputs.foreign_state_samples"/> <column name="inputs.withheld_states"/>
    <column name="inputs.command_max_s"/> <column name="inputs.trim_in_progress"/> <column name="snapshots.saved"/> <column name="snapshots.last_restored"/>
    <column name="snapshots.failed"/>
  </file>
  <!-- The complete record helix-replay republishes: every field of every sample. -->
  <file name="vehicle_state_full.csv" topic="VehicleState">
    <column name="vehicle_id"/> <column name="frame"/> <column name="x_n_m"/> <column name="y_e_m"/>
    <column name="z_d_m"/> <column name="phi_rad"/> <column name="theta_rad"/> <column name="psi_rad"/>
    <column name="u_mps"/> <column name="v_mps"/> <column name="w_mps"/> <column name="p_radps"/>
    <column name="q_radps"/> <column name="r_radps"/> <column name="ax_mps2"/> <column name="ay_mps2"/>
    <column name="az_mps2"/> <column name="airspeed_mps"/> <column name="altitude_m"/> <column name="beta_0_rad"/>
    <column name="beta_1c_rad"/> <column name="beta_1s_rad"/> <column name="lambda_0"/> <column name="lambda_1c"/>
    <column name="lambda_1s"/> <column name="lambda_0_tail"/> <column name="collective"/> <column name="lateral_cyclic"/>
    <column name="longitudinal_cyclic"/> <column name="pedal"/> <column name="thrust_n"/> <column name="torque_nm"/>
    <column name="power_w"/> <column name="height_agl_m"/> <column name="rotor_speed_radps"/>
  </file>
  <file name="pilot_controls_full.csv" topic="PilotControls">
    <column name="vehicle_id"/> <column name="source_id"/> <column name="sample"/> <column name="collective"/>
    <column name="lateral_cyclic"/> <column name="longitudinal_cyclic"/> <column name="pedal"/>
  </file>
</log>
