<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="t1" length="4.16" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t2" length="4.74" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t3" length="4.37" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t4" length="4.24" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t5" length="4.39" width="1.65" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t6" length="5.06" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t7" length="4.87" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t8" length="4.68" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t9" length="5.42" width="1.96" maxSpeed="15.08" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t10" length="4.15" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t11" length="4.50" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t12" length="4.41" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t13" length="4.75" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t14" length="4.43" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t15" length="4.85" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t16" length="4.42" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t17" length="3.89" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t18" length="4.55" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t19" length="4.69" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t20" length="4.42" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t21" length="4.76" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t22" length="4.27" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t23" length="5.23" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t24" length="4.09" width="1.65" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t25" length="5.24" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t26" length="4.56" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t27" length="4.87" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t28" length="4.22" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t29" length="4.27" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t30" length="4.39" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t31" length="4.14" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t32" length="4.45" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t33" length="5.30" width="2.02" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t34" length="4.49" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t35" length="4.52" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t36" length="4.61" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t37" length="4.63" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t38" length="4.27" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t39" length="4.14" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t40" length="4.81" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t41" length="4.88" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t42" length="4.50" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t43" length="4.31" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t44" length="4.34" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t45" length="4.60" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t46" length="4.22" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t47" length="4.76" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t48" length="4.72" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t49" length="4.05" width="1.62" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t50" length="3.80" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t51" length="3.80" width="1.63" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t52" length="4.65" width="1.81" maxSpeed="15.24" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t53" length="4.80" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t54" length="5.14" width="2.10" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t55" length="4.61" width="1.82" maxSpeed="16.10" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t56" length="4.15" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t57" length="4.72" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t58" length="5.31" width="2.07" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t59" length="5.49" width="2.08" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t60" length="4.47" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t61" length="4.46" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t62" length="4.33" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t63" length="4.20" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t64" length="4.20" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t65" length="4.75" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t66" length="4.37" width="1.84" maxSpeed="16.06" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t67" length="4.68" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t68" length="4.63" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t69" length="4.32" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t70" length="4.83" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t71" length="4.30" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t72" length="4.71" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t73" length="4.77" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t74" length="4.21" width="1.69" maxSpeed="15.12" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t75" length="4.41" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t76" length="3.80" width="1.64" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t77" length="4.72" width="1.83" maxSpeed="15.31" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t78" length="4.51" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t79" length="4.61" width="1.92" maxSpeed="15.46" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t80" length="4.25" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t81" length="4.25" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t82" length="3.80" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t83" length="4.90" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t84" length="4.32" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t85" length="5.42" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t86" length="4.65" width="1.86" maxSpeed="15.16" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t87" length="4.75" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t88" length="4.64" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t89" length="4.98" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t90" length="5.23" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t91" length="4.45" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t92" length="4.17" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t93" length="4.28" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t94" length="4.69" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t95" length="4.34" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t96" length="3.99" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t97" length="4.38" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t98" length="4.60" width="1.77" maxSpeed="15.50" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t99" length="4.81" width="1.94" maxSpeed="15.03" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t100" length="4.70" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t101" length="5.41" width="2.10" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t102" length="4.23" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t103" length="4.50" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t104" length="5.13" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t105" length="4.72" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t106" length="4.47" width="1.80" maxSpeed="15.07" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t107" length="5.00" width="2.02" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t108" length="4.53" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t109" length="5.13" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t110" length="4.52" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t111" length="4.63" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t112" length="3.80" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t113" length="4.39" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t114" length="4.45" width="1.74" maxSpeed="15.08" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t115" length="5.04" width="2.01" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t116" length="4.80" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t117" length="4.77" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t118" length="4.38" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t119" length="4.30" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t120" length="4.79" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t121" length="4.61" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t122" length="4.70" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t123" length="4.30" width="1.74" maxSpeed="15.46" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t124" length="3.80" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t125" length="4.76" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t126" length="4.79" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t127" length="4.66" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t128" length="4.88" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t129" length="4.45" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t130" length="4.62" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t131" length="4.37" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t132" length="4.60" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t133" length="4.63" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t134" length="4.34" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t135" length="4.38" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t136" length="4.29" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t137" length="4.88" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t138" length="4.73" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t139" length="5.04" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t140" length="4.85" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t141" length="4.47" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t142" length="4.70" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t143" length="4.62" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t144" length="4.91" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vehicle id="1" type="t1" depart="0.7" departLane="0" departPos="3.96" departSpeed="11.90" arrivalPos="84.19" insertionChecks="none" speedFactor="1.117">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="2" type="t2" depart="0.8" departLane="0" departPos="4.54" departSpeed="11.53" arrivalPos="83.29" insertionChecks="none" speedFactor="1.083">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="3" type="t3" depart="2.2" departLane="0" departPos="4.17" departSpeed="8.30" arrivalPos="83.70" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="4" type="t4" depart="2.3" departLane="0" departPos="4.04" departSpeed="10.03" arrivalPos="83.73" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="5" type="t5" depart="3.3" departLane="0" departPos="4.19" departSpeed="9.72" arrivalPos="83.71" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="6" type="t6" depart="7.4" departLane="0" departPos="4.86" departSpeed="11.64" arrivalPos="83.74" insertionChecks="none" speedFactor="1.093">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="7" type="t7" depart="13.4" departLane="0" departPos="4.67" departSpeed="10.96" arrivalPos="83.39" insertionChecks="none" speedFactor="1.029">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="8" type="t8" depart="13.6" departLane="0" departPos="4.48" departSpeed="9.38" arrivalPos="83.54" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="9" type="t9" depart="15.1" departLane="0" departPos="5.22" departSpeed="7.00" arrivalPos="83.66" insertionChecks="none" speedFactor="1.181">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="10" type="t10" depart="16.7" departLane="0" departPos="3.95" departSpeed="10.67" arrivalPos="83.87" insertionChecks="none" speedFactor="1.002">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="11" type="t11" depart="18.8" departLane="0" departPos="4.30" departSpeed="10.69" arrivalPos="83.83" insertionChecks="none" speedFactor="1.032">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="12" type="t12" depart="19.1" departLane="0" departPos="4.21" departSpeed="10.69" arrivalPos="83.81" insertionChecks="none" speedFactor="1.004">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="13" type="t13" depart="28.5" departLane="0" departPos="4.55" departSpeed="12.02" arrivalPos="83.76" insertionChecks="none" speedFactor="1.129">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="14" type="t14" depart="29.5" departLane="0" departPos="4.23" departSpeed="10.50" arrivalPos="83.60" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="15" type="t15" depart="30.9" departLane="0" departPos="4.65" departSpeed="11.57" arrivalPos="83.72" insertionChecks="none" speedFactor="1.087">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="16" type="t16" depart="40.7" departLane="0" departPos="4.22" departSpeed="11.80" arrivalPos="83.79" insertionChecks="none" speedFactor="1.108">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="17" type="t17" depart="46.0" departLane="0" departPos="3.69" departSpeed="11.49" arrivalPos="83.55" insertionChecks="none" speedFactor="1.079">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="18" type="t18" depart="46.2" departLane="0" departPos="4.35" departSpeed="11.29" arrivalPos="83.90" insertionChecks="none" speedFactor="1.061">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="19" type="t19" depart="47.5" departLane="0" departPos="4.49" departSpeed="10.32" arrivalPos="83.81" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="20" type="t20" depart="47.6" departLane="0" departPos="4.22" departSpeed="11.39" arrivalPos="84.33" insertionChecks="none" speedFactor="1.070">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="21" type="t21" depart="48.6" departLane="0" departPos="4.56" departSpeed="11.11" arrivalPos="84.07" insertionChecks="none" speedFactor="1.044">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="22" type="t22" depart="51.6" departLane="0" departPos="4.07" departSpeed="12.07" arrivalPos="83.31" insertionChecks="none" speedFactor="1.134">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="23" type="t23" depart="54.0" departLane="0" departPos="5.03" departSpeed="11.28" arrivalPos="83.88" insertionChecks="none" speedFactor="1.059">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="24" type="t24" depart="56.5" departLane="0" departPos="3.89" departSpeed="10.57" arrivalPos="84.11" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="25" type="t25" depart="58.3" departLane="0" departPos="5.04" departSpeed="10.89" arrivalPos="82.97" insertionChecks="none" speedFactor="1.023">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="26" type="t26" depart="58.5" departLane="0" departPos="4.36" departSpeed="10.78" arrivalPos="83.47" insertionChecks="none" speedFactor="1.012">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="27" type="t27" depart="58.6" departLane="0" departPos="4.67" departSpeed="9.35" arrivalPos="83.98" insertionChecks="none" speedFactor="1.110">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="28" type="t28" depart="58.6" departLane="0" departPos="4.02" departSpeed="11.83" arrivalPos="83.44" insertionChecks="none" speedFactor="1.111">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="29" type="t29" depart="60.2" departLane="0" departPos="4.07" departSpeed="9.61" arrivalPos="83.74" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="30" type="t30" depart="61.4" departLane="0" departPos="4.19" departSpeed="11.44" arrivalPos="83.54" insertionChecks="none" speedFactor="1.074">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="31" type="t31" depart="63.8" departLane="0" departPos="3.94" departSpeed="10.73" arrivalPos="83.57" insertionChecks="none" speedFactor="1.008">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="32" type="t32" depart="66.0" departLane="0" departPos="4.25" departSpeed="10.29" arrivalPos="83.61" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="33" type="t33" depart="69.5" departLane="0" departPos="5.10" departSpeed="11.14" arrivalPos="83.05" insertionChecks="none" speedFactor="1.046">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="34" type="t34" depart="70.5" departLane="0" departPos="4.29" departSpeed="11.03" arrivalPos="83.44" insertionChecks="none" speedFactor="1.036">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="35" type="t35" depart="70.5" departLane="0" departPos="4.32" departSpeed="11.50" arrivalPos="83.58" insertionChecks="none" speedFactor="1.080">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="36" type="t36" depart="71.7" departLane="0" departPos="4.41" departSpeed="11.07" arrivalPos="83.76" insertionChecks="none" speedFactor="1.040">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="37" type="t37" depart="72.5" departLane="0" departPos="4.43" departSpeed="9.99" arrivalPos="83.67" insertionChecks="none" speedFactor="1.130">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="38" type="t38" depart="74.2" departLane="0" departPos="4.07" departSpeed="8.45" arrivalPos="84.05" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="39" type="t39" depart="76.0" departLane="0" departPos="3.94" departSpeed="8.94" arrivalPos="83.72" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="40" type="t40" depart="77.9" departLane="0" departPos="4.61" departSpeed="11.58" arrivalPos="83.06" insertionChecks="none" speedFactor="1.088">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="41" type="t41" depart="81.0" departLane="0" departPos="4.68" departSpeed="11.07" arrivalPos="83.96" insertionChecks="none" speedFactor="1.040">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="42" type="t42" depart="81.6" departLane="0" departPos="4.30" departSpeed="10.39" arrivalPos="83.43" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="43" type="t43" depart="82.8" departLane="0" departPos="4.11" departSpeed="11.25" arrivalPos="83.97" insertionChecks="none" speedFactor="1.056">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="44" type="t44" depart="83.4" departLane="0" departPos="4.14" departSpeed="10.75" arrivalPos="83.87" insertionChecks="none" speedFactor="1.070">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="45" type="t45" depart="85.4" departLane="0" departPos="4.40" departSpeed="9.86" arrivalPos="83.65" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="46" type="t46" depart="89.0" departLane="0" departPos="4.02" departSpeed="10.19" arrivalPos="83.55" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="47" type="t47" depart="89.6" departLane="0" departPos="4.56" departSpeed="11.11" arrivalPos="83.16" insertionChecks="none" speedFactor="1.044">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="48" type="t48" depart="91.0" departLane="0" departPos="4.52" departSpeed="9.24" arrivalPos="84.00" insertionChecks="none" speedFactor="1.024">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="49" type="t49" depart="93.3" departLane="0" departPos="3.85" departSpeed="10.15" arrivalPos="83.75" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="50" type="t50" depart="96.3" departLane="0" departPos="3.60" departSpeed="11.74" arrivalPos="83.93" insertionChecks="none" speedFactor="1.102">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="51" type="t51" depart="97.1" departLane="0" departPos="3.60" departSpeed="11.48" arrivalPos="83.99" insertionChecks="none" speedFactor="1.078">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="52" type="t52" depart="101.1" departLane="0" departPos="4.45" departSpeed="12.70" arrivalPos="83.09" insertionChecks="none" speedFactor="1.193">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="53" type="t53" depart="101.2" departLane="0" departPos="4.60" departSpeed="10.80" arrivalPos="83.29" insertionChecks="none" speedFactor="1.014">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="54" type="t54" depart="105.5" departLane="0" departPos="4.94" departSpeed="11.75" arrivalPos="83.16" insertionChecks="none" speedFactor="1.104">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="55" type="t55" depart="106.9" departLane="0" departPos="4.41" departSpeed="13.42" arrivalPos="82.96" insertionChecks="none" speedFactor="1.260">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="56" type="t56" depart="109.3" departLane="0" departPos="3.95" departSpeed="10.69" arrivalPos="84.40" insertionChecks="none" speedFactor="1.004">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="57" type="t57" depart="110.0" departLane="0" departPos="4.52" departSpeed="11.04" arrivalPos="83.61" insertionChecks="none" speedFactor="1.036">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="58" type="t58" depart="111.8" departLane="0" departPos="5.11" departSpeed="11.31" arrivalPos="83.15" insertionChecks="none" speedFactor="1.125">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="59" type="t59" depart="113.3" departLane="0" departPos="5.29" departSpeed="11.24" arrivalPos="83.58" insertionChecks="none" speedFactor="1.055">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="60" type="t60" depart="113.5" departLane="0" departPos="4.27" departSpeed="10.03" arrivalPos="83.82" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="61" type="t61" depart="114.5" departLane="0" departPos="4.26" departSpeed="8.94" arrivalPos="83.59" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="62" type="t62" depart="121.1" departLane="0" departPos="4.13" departSpeed="10.26" arrivalPos="83.54" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="63" type="t63" depart="123.9" departLane="0" departPos="4.00" departSpeed="11.63" arrivalPos="83.34" insertionChecks="none" speedFactor="1.092">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="64" type="t64" depart="125.6" departLane="0" departPos="4.00" departSpeed="10.20" arrivalPos="84.03" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="65" type="t65" depart="126.0" departLane="0" departPos="4.55" departSpeed="10.67" arrivalPos="83.42" insertionChecks="none" speedFactor="1.002">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="66" type="t66" depart="129.1" departLane="0" departPos="4.17" departSpeed="12.85" arrivalPos="84.27" insertionChecks="none" speedFactor="1.257">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="67" type="t67" depart="130.5" departLane="0" departPos="4.48" departSpeed="11.39" arrivalPos="83.30" insertionChecks="none" speedFactor="1.070">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="68" type="t68" depart="132.1" departLane="0" departPos="4.43" departSpeed="10.79" arrivalPos="83.98" insertionChecks="none" speedFactor="1.013">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="69" type="t69" depart="132.2" departLane="0" departPos="4.12" departSpeed="11.11" arrivalPos="83.40" insertionChecks="none" speedFactor="1.044">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="70" type="t70" depart="132.4" departLane="0" departPos="4.63" departSpeed="11.06" arrivalPos="83.24" insertionChecks="none" speedFactor="1.061">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="71" type="t71" depart="137.3" departLane="0" departPos="4.10" departSpeed="11.92" arrivalPos="83.80" insertionChecks="none" speedFactor="1.119">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="72" type="t72" depart="139.2" departLane="0" departPos="4.51" departSpeed="11.55" arrivalPos="83.41" insertionChecks="none" speedFactor="1.085">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="73" type="t73" depart="139.2" departLane="0" departPos="4.57" departSpeed="11.25" arrivalPos="84.05" insertionChecks="none" speedFactor="1.056">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="74" type="t74" depart="139.6" departLane="0" departPos="4.01" departSpeed="12.60" arrivalPos="83.75" insertionChecks="none" speedFactor="1.183">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="75" type="t75" depart="141.2" departLane="0" departPos="4.21" departSpeed="11.49" arrivalPos="84.07" insertionChecks="none" speedFactor="1.079">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="76" type="t76" depart="142.4" departLane="0" departPos="3.60" departSpeed="12.43" arrivalPos="83.55" insertionChecks="none" speedFactor="1.168">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="77" type="t77" depart="142.9" departLane="0" departPos="4.52" departSpeed="12.76" arrivalPos="84.08" insertionChecks="none" speedFactor="1.198">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="78" type="t78" depart="145.3" departLane="0" departPos="4.31" departSpeed="11.63" arrivalPos="83.82" insertionChecks="none" speedFactor="1.092">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="79" type="t79" depart="147.1" departLane="0" departPos="4.41" departSpeed="12.88" arrivalPos="83.50" insertionChecks="none" speedFactor="1.210">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="80" type="t80" depart="148.6" departLane="0" departPos="4.05" departSpeed="10.80" arrivalPos="83.69" insertionChecks="none" speedFactor="1.014">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="81" type="t81" depart="154.1" departLane="0" departPos="4.05" departSpeed="10.59" arrivalPos="83.46" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="82" type="t82" depart="155.0" departLane="0" departPos="3.60" departSpeed="12.49" arrivalPos="83.91" insertionChecks="none" speedFactor="1.173">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="83" type="t83" depart="158.4" departLane="0" departPos="4.70" departSpeed="10.93" arrivalPos="83.36" insertionChecks="none" speedFactor="1.027">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="84" type="t84" depart="159.3" departLane="0" departPos="4.12" departSpeed="11.63" arrivalPos="83.64" insertionChecks="none" speedFactor="1.092">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="85" type="t85" depart="165.4" departLane="0" departPos="5.22" departSpeed="10.51" arrivalPos="83.80" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="86" type="t86" depart="167.4" departLane="0" departPos="4.45" departSpeed="12.63" arrivalPos="83.14" insertionChecks="none" speedFactor="1.187">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="87" type="t87" depart="172.2" departLane="0" departPos="4.55" departSpeed="10.27" arrivalPos="84.15" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="88" type="t88" depart="173.4" departLane="0" departPos="4.44" departSpeed="8.94" arrivalPos="83.65" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="89" type="t89" depart="174.3" departLane="0" departPos="4.78" departSpeed="11.56" arrivalPos="83.85" insertionChecks="none" speedFactor="1.086">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="90" type="t90" depart="175.2" departLane="0" departPos="5.03" departSpeed="11.12" arrivalPos="83.75" insertionChecks="none" speedFactor="1.054">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="91" type="t91" depart="179.2" departLane="0" departPos="4.25" departSpeed="12.36" arrivalPos="84.00" insertionChecks="none" speedFactor="1.161">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="92" type="t92" depart="181.1" departLane="0" departPos="3.97" departSpeed="11.03" arrivalPos="83.50" insertionChecks="none" speedFactor="1.046">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="93" type="t93" depart="185.3" departLane="0" departPos="4.08" departSpeed="10.87" arrivalPos="84.13" insertionChecks="none" speedFactor="1.021">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="94" type="t94" depart="186.2" departLane="0" departPos="4.49" departSpeed="11.59" arrivalPos="83.75" insertionChecks="none" speedFactor="1.089">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="95" type="t95" depart="188.9" departLane="0" departPos="4.14" departSpeed="11.38" arrivalPos="84.06" insertionChecks="none" speedFactor="1.069">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="96" type="t96" depart="192.3" departLane="0" departPos="3.79" departSpeed="10.93" arrivalPos="83.63" insertionChecks="none" speedFactor="1.027">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="97" type="t97" depart="194.0" departLane="0" departPos="4.18" departSpeed="11.10" arrivalPos="83.73" insertionChecks="none" speedFactor="1.043">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="98" type="t98" depart="196.7" departLane="0" departPos="4.40" departSpeed="12.91" arrivalPos="83.20" insertionChecks="none" speedFactor="1.213">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="99" type="t99" depart="202.3" departLane="0" departPos="4.61" departSpeed="12.52" arrivalPos="83.01" insertionChecks="none" speedFactor="1.176">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="100" type="t100" depart="203.9" departLane="0" departPos="4.50" departSpeed="9.91" arrivalPos="83.54" insertionChecks="none" speedFactor="1.030">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="101" type="t101" depart="213.9" departLane="0" departPos="5.21" departSpeed="10.87" arrivalPos="83.26" insertionChecks="none" speedFactor="1.021">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="102" type="t102" depart="214.6" departLane="0" departPos="4.03" departSpeed="10.92" arrivalPos="83.75" insertionChecks="none" speedFactor="1.026">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="103" type="t103" depart="217.0" departLane="0" departPos="4.30" departSpeed="9.66" arrivalPos="83.47" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="104" type="t104" depart="219.6" departLane="0" departPos="4.93" departSpeed="11.52" arrivalPos="83.01" insertionChecks="none" speedFactor="1.116">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="105" type="t105" depart="220.7" departLane="0" departPos="4.52" departSpeed="11.31" arrivalPos="83.26" insertionChecks="none" speedFactor="1.063">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="106" type="t106" depart="223.8" departLane="0" departPos="4.27" departSpeed="12.56" arrivalPos="84.24" insertionChecks="none" speedFactor="1.179">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="107" type="t107" depart="226.6" departLane="0" departPos="4.80" departSpeed="11.50" arrivalPos="83.67" insertionChecks="none" speedFactor="1.080">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="108" type="t108" depart="232.5" departLane="0" departPos="4.33" departSpeed="11.07" arrivalPos="83.97" insertionChecks="none" speedFactor="1.039">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="109" type="t109" depart="233.0" departLane="0" departPos="4.93" departSpeed="10.32" arrivalPos="83.44" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="110" type="t110" depart="236.3" departLane="0" departPos="4.32" departSpeed="12.41" arrivalPos="83.91" insertionChecks="none" speedFactor="1.166">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="111" type="t111" depart="238.0" departLane="0" departPos="4.43" departSpeed="10.87" arrivalPos="83.23" insertionChecks="none" speedFactor="1.021">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="112" type="t112" depart="239.5" departLane="0" departPos="3.60" departSpeed="11.93" arrivalPos="83.72" insertionChecks="none" speedFactor="1.120">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="113" type="t113" depart="241.5" departLane="0" departPos="4.19" departSpeed="11.43" arrivalPos="84.38" insertionChecks="none" speedFactor="1.073">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="114" type="t114" depart="245.1" departLane="0" departPos="4.25" departSpeed="12.57" arrivalPos="83.96" insertionChecks="none" speedFactor="1.180">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="115" type="t115" depart="245.2" departLane="0" departPos="4.84" departSpeed="11.59" arrivalPos="83.08" insertionChecks="none" speedFactor="1.089">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="116" type="t116" depart="246.4" departLane="0" departPos="4.60" departSpeed="8.72" arrivalPos="84.05" insertionChecks="none" speedFactor="1.173">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="117" type="t117" depart="247.7" departLane="0" departPos="4.57" departSpeed="6.52" arrivalPos="83.92" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="118" type="t118" depart="250.9" departLane="0" departPos="4.18" departSpeed="11.75" arrivalPos="83.29" insertionChecks="none" speedFactor="1.104">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="119" type="t119" depart="251.7" departLane="0" departPos="4.10" departSpeed="10.50" arrivalPos="83.76" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="120" type="t120" depart="254.5" departLane="0" departPos="4.59" departSpeed="9.83" arrivalPos="84.12" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="121" type="t121" depart="255.7" departLane="0" departPos="4.41" departSpeed="9.75" arrivalPos="84.05" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="122" type="t122" depart="256.1" departLane="0" departPos="4.50" departSpeed="8.04" arrivalPos="83.83" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="123" type="t123" depart="258.2" departLane="0" departPos="4.10" departSpeed="12.88" arrivalPos="84.19" insertionChecks="none" speedFactor="1.210">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="124" type="t124" depart="262.9" departLane="0" departPos="3.60" departSpeed="11.73" arrivalPos="84.55" insertionChecks="none" speedFactor="1.101">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="125" type="t125" depart="263.0" departLane="0" departPos="4.56" departSpeed="10.67" arrivalPos="83.18" insertionChecks="none" speedFactor="1.002">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="126" type="t126" depart="265.5" departLane="0" departPos="4.59" departSpeed="10.68" arrivalPos="84.10" insertionChecks="none" speedFactor="1.003">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="127" type="t127" depart="266.8" departLane="0" departPos="4.46" departSpeed="9.96" arrivalPos="83.73" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="128" type="t128" depart="269.0" departLane="0" departPos="4.68" departSpeed="11.40" arrivalPos="84.05" insertionChecks="none" speedFactor="1.071">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="129" type="t129" depart="270.7" departLane="0" departPos="4.25" departSpeed="11.37" arrivalPos="84.28" insertionChecks="none" speedFactor="1.068">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="130" type="t130" depart="273.3" departLane="0" departPos="4.42" departSpeed="11.02" arrivalPos="83.57" insertionChecks="none" speedFactor="1.035">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="131" type="t131" depart="274.8" departLane="0" departPos="4.17" departSpeed="10.65" arrivalPos="84.38" insertionChecks="none" speedFactor="1.001">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="132" type="t132" depart="275.7" departLane="0" departPos="4.40" departSpeed="9.78" arrivalPos="2.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026"/>
  </vehicle>
  <vehicle id="133" type="t133" depart="276.1" departLane="0" departPos="4.43" departSpeed="12.41" arrivalPos="83.28" insertionChecks="none" speedFactor="1.166">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="134" type="t134" depart="278.4" departLane="0" departPos="4.14" departSpeed="11.69" arrivalPos="4.32" insertionChecks="none" speedFactor="1.098">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023"/>
  </vehicle>
  <vehicle id="135" type="t135" depart="283.0" departLane="0" departPos="4.18" departSpeed="10.97" arrivalPos="2.51" insertionChecks="none" speedFactor="1.030">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006"/>
  </vehicle>
  <vehicle id="136" type="t136" depart="283.1" departLane="0" departPos="4.09" departSpeed="11.14" arrivalPos="9.91" insertionChecks="none" speedFactor="1.046">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="137" type="t137" depart="284.7" departLane="0" departPos="4.68" departSpeed="11.16" arrivalPos="5.78" insertionChecks="none" speedFactor="1.048">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="138" type="t138" depart="289.1" departLane="0" departPos="4.53" departSpeed="11.26" arrivalPos="85.39" insertionChecks="none" speedFactor="1.057">
    <route edges="30016"/>
  </vehicle>
  <vehicle id="139" type="t139" depart="293.2" departLane="0" departPos="4.84" departSpeed="11.77" arrivalPos="78.82" insertionChecks="none" speedFactor="1.106">
    <route edges="30008"/>
  </vehicle>
  <vehicle id="140" type="t140" depart="294.0" departLane="0" departPos="4.65" departSpeed="11.99" arrivalPos="64.92" insertionChecks="none" speedFactor="1.126">
    <route edges="30016"/>
  </vehicle>
  <vehicle id="141" type="t141" depart="294.4" departLane="0" departPos="4.27" departSpeed="8.08" arrivalPos="55.33" insertionChecks="none" speedFactor="1.000">
    <route edges="30008"/>
  </vehicle>
  <vehicle id="142" type="t142" depart="295.9" departLane="0" departPos="4.50" departSpeed="10.64" arrivalPos="45.64" insertionChecks="none" speedFactor="1.000">
    <route edges="30000"/>
  </vehicle>
  <vehicle id="143" type="t143" depart="297.3" departLane="0" departPos="4.42" departSpeed="11.40" arrivalPos="32.62" insertionChecks="none" speedFactor="1.071">
    <route edges="30016"/>
  </vehicle>
  <vehicle id="144" type="t144" depart="298.5" departLane="0" departPos="4.71" departSpeed="10.44" arrivalPos="17.89" insertionChecks="none" speedFactor="1.000">
    <route edges="30008"/>
  </vehicle>
</routes>
