#!/usr/bin/env python3
# graspscope: bench/annotate_scene_script.py — an annotate-scene script for a synthetic scene
# whose annotations are known: each object dropped at its centre's pixel, placed 1 cm and 10
# degrees off its true pose (the axis changes with the object), then snapped unless the camera
# sees under 500 of its pixels (then it stays where it was placed).
#   annotate_scene_script.py TRUTH_ROOT OUT.json [SNAPS] [--write]
# SNAPS: how many objects are snapped (default all); --write ends with write_scene.
import json, sys, numpy as np, xml.etree.ElementTree as ET
root = sys.argv[1]; out = sys.argv[2]
snap_n = int(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[3] != '--write' else 10**9
t = ET.parse(root + '/scenes/scene_0000/kinect/annotations/0000.xml').getroot()
K = np.load(root + '/scenes/scene_0000/kinect/camK.npy')
def quat2mat(q):
    w,x,y,z = q
    return np.array([[1-2*(y*y+z*z),2*(x*y-z*w),2*(x*z+y*w)],[2*(x*y+z*w),1-2*(x*x+z*z),2*(y*z-x*w)],[2*(x*z-y*w),2*(y*z+x*w),1-2*(x*x+y*y)]])
acts=[]
from graspscope import read_png
label = read_png(root + '/scenes/scene_0000/kinect/label/0000.png')
for i,o in enumerate(t.findall('obj')):
    oid=int(o.find('obj_id').text)
    pos=np.array([float(v) for v in o.find('pos_in_world').text.split()])
    q=np.array([float(v) for v in o.find('ori_in_world').text.split()])
    R=quat2mat(q)
    u=K[0,0]*pos[0]/pos[2]+K[0,2]; v=K[1,1]*pos[1]/pos[2]+K[1,2]
    acts.append({"add":{"model":oid,"pixel":[u,v]}})
    ax=np.array([1.0+i,2.0-i,0.5*i+1]); ax/=np.linalg.norm(ax)
    a=np.radians(10); Kx=np.array([[0,-ax[2],ax[1]],[ax[2],0,-ax[0]],[-ax[1],ax[0],0]])
    Rp=np.eye(3)+np.sin(a)*Kx+(1-np.cos(a))*Kx@Kx
    M=np.eye(4); M[:3,:3]=Rp@R; M[:3,3]=pos+0.01*np.array([-ax[1],ax[0],0])/np.linalg.norm([ax[1],ax[0]])
    acts.append({"set_pose":M.flatten().tolist()})
    if i < snap_n and (label == oid + 1).sum() >= 500: acts.append({"snap":True})
if "--write" in sys.argv: acts.append({"write_scene": True})
json.dump({"version": 1, "actions": acts}, open(out, "w"))
