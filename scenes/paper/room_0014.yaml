format: pipetool/scene-1
name: room_0014
cell: 0.1
room: [5.7, 6.8, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.8]
- kind: column
  min: [0.0, 6.3, 0.0]
  max: [0.5, 6.8, 3.8]
- kind: column
  min: [5.2, 0.0, 0.0]
  max: [5.7, 0.5, 3.8]
- kind: column
  min: [5.2, 6.3, 0.0]
  max: [5.7, 6.8, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [5.7, 0.4, 3.8]
  role: main
- kind: beam
  min: [0.0, 6.4, 3.2]
  max: [5.7, 6.8, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 6.8, 3.8]
  role: main
- kind: beam
  min: [5.3, 0.0, 3.2]
  max: [5.7, 6.8, 3.8]
  role: main
- kind: beam
  min: [2.6, 0.0, 3.5]
  max: [2.9, 6.8, 3.8]
  role: secondary
pipes:
- id: p1
  start: [4.05, 0.0, 0.75]
  end: [1.35, 6.8, 2.95]
  diameter: 0.1
